// Setups (load, save), the object tree, and parameters by name through the
// properties machinery of the editor (FWParameterTree, FWPropertiesModel).
#include "python/Bindings.h"

#include "python/Conversions.h"
#include "python/Handles.h"

#include "framework/ExtendedConnectorClass.h"
#include "framework/FWParameterTree.h"
#include "framework/FWPropertiesModel.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include <pybind11/stl.h>

#include <climits>
#include <optional>

namespace py = pybind11;
using Conversions::qstr;
using Conversions::str;

namespace {

// ---- parameters -------------------------------------------------------

struct Parameter {
    QString section;
    FWParameterTreeItem item;
};

std::vector<FWParameterTreeItem> sectionsOf(FWSerializable& object) {
    FWTreeSavingArchive archive;
    object.serializeParameters(archive);
    return archive.tree().children;
}

// The object's name, shown (and renamed) as the editor's first section.
Parameter nameParameter(const FWSerializable& object) {
    Parameter p;
    p.section = QString::fromLatin1(FWPropertiesModel::objectSection);
    p.item.name = QStringLiteral("name");
    p.item.typeName = QStringLiteral("string");
    p.item.value = object.name();
    p.item.editable = true;
    return p;
}

// `key` is a parameter name, or SECTION/NAME where the name alone is
// ambiguous.
Parameter findParameter(FWSerializable& object, const std::string& key) {
    const QString k = qstr(key);
    const int slash = k.indexOf(QLatin1Char('/'));
    const QString section = slash >= 0 ? k.left(slash) : QString();
    const QString name = slash >= 0 ? k.mid(slash + 1) : k;
    if (name == QLatin1String("name") &&
        (section.isEmpty() || section == QLatin1String(FWPropertiesModel::objectSection)))
        return nameParameter(object);
    std::vector<Parameter> matches;
    QStringList known;
    for (const FWParameterTreeItem& s : sectionsOf(object))
        for (const FWParameterTreeItem& p : s.children) {
            known << p.name;
            if (p.name == name && (section.isEmpty() || s.name == section)) matches.push_back({s.name, p});
        }
    if (matches.empty())
        throw FWError("no parameter '" + key + "' (it has: name, " + str(known.join(QStringLiteral(", "))) + ")",
                      object.errorLocation());
    if (matches.size() > 1) {
        std::string where;
        for (const Parameter& m : matches) where += (where.empty() ? "'" : ", '") + str(m.section) + "/" + key + "'";
        throw FWError("parameter '" + key + "' is in more than one section; name one of " + where,
                      object.errorLocation());
    }
    return matches.front();
}

// The declared link (ExtendedConnectorClass) a reference parameter is, or null.
const ExtendedConnectorClass::ConnectedSerializable* linkNamed(FWSerializable& object, const QString& name) {
    auto* owner = dynamic_cast<ExtendedConnectorClass*>(&object);
    if (!owner) return nullptr;
    for (const ExtendedConnectorClass::ConnectedSerializable& link : owner->connectedSerializables())
        if (link.name == name) return &link;
    return nullptr;
}

py::object valueOf(const SetupPtr& setup, FWSerializable& object, const FWParameterTreeItem& p) {
    const QString& t = p.typeName;
    // A link is the linked object (None when unset).
    if (t == QLatin1String("reference"))
        if (const auto* link = linkNamed(object, p.name)) return wrap(setup, link->get());
    if (t == QLatin1String("bool")) return py::bool_(p.value.toBool());
    if (t == QLatin1String("int") || t == QLatin1String("int64")) return py::int_(p.value.toLongLong());
    if (t == QLatin1String("double")) return py::float_(p.value.toDouble());
    // Strings, enums (the value's name) and the display text of the rest.
    return py::str(str(p.value.toString()));
}

std::string describe(const py::handle& value) { return str(qstr(py::repr(value))); }

// The Python value as the QVariant the editor would pass for this
// parameter; the range and the enum names are checked by the archive.
QVariant variantFor(const Parameter& p, const py::handle& value, const FWSerializable& object) {
    // Worded as the editor's refusals are ("parameter 'x': ..."), see setParameter.
    auto refuse = [&](const std::string& problem) {
        return FWError("parameter '" + str(p.item.name) + "': " + problem, object.errorLocation());
    };
    const QString& t = p.item.typeName;
    const bool isBool = PyBool_Check(value.ptr());
    const bool isInt = !isBool && PyLong_Check(value.ptr());
    if (t == QLatin1String("bool")) {
        if (!isBool) throw refuse("expected True or False, got " + describe(value));
        return QVariant(value.cast<bool>());
    }
    // Integers beyond the parameter's C++ type are refused here, before Qt
    // would silently truncate them.
    auto integer = [&](bool wide) {
        int overflow = 0;
        const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
        if (overflow || (!wide && (v < INT_MIN || v > INT_MAX)))
            throw refuse("value " + describe(value) + " does not fit " + (wide ? "a 64-bit" : "a 32-bit") + " integer");
        return QVariant(static_cast<qlonglong>(v));
    };
    if (t == QLatin1String("int") || t == QLatin1String("int64")) {
        if (!isInt) throw refuse("expected an integer, got " + describe(value));
        return integer(t == QLatin1String("int64"));
    }
    if (t == QLatin1String("double")) {
        if (!isInt && !PyFloat_Check(value.ptr())) throw refuse("expected a number, got " + describe(value));
        return QVariant(value.cast<double>());
    }
    // An enum by index: the archive takes an Int variant as one.
    if (t == QLatin1String("enum") && isInt) return QVariant(integer(false).toInt());
    if (!PyUnicode_Check(value.ptr())) throw refuse("expected a string, got " + describe(value));
    return QVariant(qstr(value.cast<std::string>()));
}

py::object getParameter(const ObjectHandle& self, const std::string& key) {
    FWSerializable& object = self.object();
    return valueOf(self.setup(), object, findParameter(object, key).item);
}

// Links are set as the editor's link dialog sets them.
void setLink(const ObjectHandle& self, FWSerializable& object, const Parameter& p, const py::handle& value) {
    FWSerializable* target = nullptr;
    if (!value.is_none()) {
        if (!py::isinstance<ObjectHandle>(value))
            throw FWError("parameter '" + str(p.item.name) + "': expected an object of this setup or None, got " +
                              describe(value),
                          object.errorLocation());
        const auto& handle = value.cast<const ObjectHandle&>();
        if (handle.setup() != self.setup())
            throw FWError("parameter '" + str(p.item.name) + "': the object belongs to another setup",
                          object.errorLocation());
        target = &handle.object();
    }
    static_cast<ExtendedConnectorClass&>(object).setConnectedSerializable(p.item.name, target);
}

void setParameter(const ObjectHandle& self, const std::string& key, const py::handle& value) {
    FWSerializable& object = self.object();
    const Parameter p = findParameter(object, key);
    if (p.item.typeName == QLatin1String("reference") && linkNamed(object, p.item.name))
        return setLink(self, object, p, value);
    const QVariant v = variantFor(p, value, object);
    QString error;
    // The editor's message names the parameter; the object is added here
    // because a script has no properties window showing which one it is.
    if (!FWPropertiesModel::applyEdit(&object, p.section, p.item.name, v, &error))
        throw FWError(str(error), object.errorLocation());
}

// name -> value; a name in more than one section appears as SECTION/NAME.
py::dict parameters(const ObjectHandle& self) {
    FWSerializable& object = self.object();
    const std::vector<FWParameterTreeItem> sections = sectionsOf(object);
    std::map<QString, int> uses;
    for (const FWParameterTreeItem& s : sections)
        for (const FWParameterTreeItem& p : s.children) ++uses[p.name];
    py::dict dict;
    dict["name"] = py::str(str(object.name()));
    for (const FWParameterTreeItem& s : sections)
        for (const FWParameterTreeItem& p : s.children) {
            const QString key = uses[p.name] > 1 || p.name == QLatin1String("name") ? s.name + "/" + p.name : p.name;
            dict[py::str(str(key))] = valueOf(self.setup(), object, p);
        }
    return dict;
}

// ---- the tree ---------------------------------------------------------

void checkType(const std::string& type) {
    if (!FWSerializableFactory::instance().isKnown(qstr(type)))
        throw FWError("unknown type '" + type + "' (fgcontrol.types() lists them)");
}

void collect(FWSerializable& object, const std::optional<std::string>& type, const std::optional<std::string>& name,
             std::vector<FWSerializable*>& out) {
    for (FWSerializable* child : object.children()) {
        if ((!type || child->inherits(qstr(*type))) && (!name || child->name() == qstr(*name))) out.push_back(child);
        collect(*child, type, name, out);
    }
}

py::list findAll(const SetupPtr& setup, FWSerializable& top, const std::optional<std::string>& type,
                 const std::optional<std::string>& name) {
    if (type) checkType(*type);
    std::vector<FWSerializable*> found;
    collect(top, type, name, found);
    py::list list;
    for (FWSerializable* o : found) list.append(wrap(setup, o));
    return list;
}

py::object findFirst(const SetupPtr& setup, FWSerializable& top, const std::string& name) {
    std::vector<FWSerializable*> found;
    collect(top, std::nullopt, name, found);
    return found.empty() ? py::object(py::none()) : wrap(setup, found.front());
}

FWSerializable& rootOf(const SetupHandle& setup) {
    setup.checkIdle();
    return *setup.root;
}

SetupPtr loadSetup(const std::string& path, bool data) {
    auto setup = std::make_shared<SetupHandle>();
    FWSetupFile::OpenedSetup opened;
    {
        // Nothing of Python is touched: the setup is not visible to it yet.
        py::gil_scoped_release nogil;
        opened = FWSetupFile::open(qstr(path), data ? FWSetupFile::DataUse::Required : FWSetupFile::DataUse::Ignore);
    }
    if (!opened.skippedBlocks.isEmpty()) {
        const std::string note =
            str(opened.dataRead) + ": skipped " + std::to_string(opened.skippedBlocks.size()) +
            " block(s) for objects the setup does not have: " + str(opened.skippedBlocks.join(QStringLiteral(", ")));
        if (PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1) < 0) throw py::error_already_set();
    }
    setup->root = std::move(opened.root);
    setup->path = qstr(path);
    return setup;
}

void saveSetup(SetupHandle& setup, const std::optional<std::string>& path) {
    const QString xml = path ? qstr(*path) : setup.path;
    if (xml.isEmpty()) throw FWError("the setup has not been loaded or saved yet; give save() a file name");
    BusyScope busy(setup, "save()");
    {
        py::gil_scoped_release nogil;
        FWSetupFile::save(*setup.root, xml, FWSetupFile::dataPathFor(xml));
    }
    setup.path = xml;
}

py::object addObject(const SetupPtr& setup, const std::string& type, const std::string& name,
                     const std::optional<ObjectHandle>& parent) {
    checkType(type);
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    if (factory.isAbstract(qstr(type))) throw FWError("type '" + type + "' is abstract and cannot be created");
    if (parent && parent->setup() != setup) throw FWError("the parent belongs to another setup");
    FWSerializable& into = parent ? parent->object() : rootOf(*setup);
    std::unique_ptr<FWSerializable> made(factory.create(qstr(type), qstr(name), nullptr));
    if (!made) throw FWError("could not create an object of type '" + type + "'");
    if (!made->acceptsParent(into))
        throw FWError("a " + type + " cannot be placed inside a " + str(into.getType()), into.errorLocation());
    FWSerializable* object = made.release();
    object->setParent(&into);
    return wrap(setup, object);
}

void removeObject(const SetupPtr& setup, const ObjectHandle& object) {
    if (object.setup() != setup) throw FWError("the object belongs to another setup");
    FWSerializable& o = object.object();
    if (&o == setup->root.get()) throw FWError("the root of a setup cannot be removed");
    delete &o;  // detaches itself from its parent; links to it become null
}

std::string reprOf(const ObjectHandle& self) {
    FWSerializable& o = self.object();
    return "<fgcontrol." + str(o.getType()) + " '" + str(o.name()) + "' id " + std::to_string(o.id()) + ">";
}

}  // namespace

namespace Bindings {

void bindSetups(py::module_& m) {
    py::class_<SetupHandle, SetupPtr>(m, "Setup", "A setup: the tree of objects of one .xml (+ .data) file pair")
        .def(py::init([] {
                 auto setup = std::make_shared<SetupHandle>();
                 setup->root = std::make_unique<FWRoot>();
                 return setup;
             }),
             "A new, empty setup")
        .def_property_readonly(
            "path",
            [](const SetupHandle& s) -> py::object {
                return s.path.isEmpty() ? py::object(py::none()) : py::object(py::str(str(s.path)));
            },
            "The .xml file last loaded or saved (None for a new setup)")
        .def_property_readonly(
            "root", [](const SetupPtr& s) { return wrap(s, &rootOf(*s)); }, "The root object (FWRoot)")
        .def("save", &saveSetup, py::arg("path") = py::none(),
             "Saves atomically as PATH and its .data beside it (default: the file last loaded or saved)")
        .def(
            "objects", [](const SetupPtr& s) { return findAll(s, rootOf(*s), std::nullopt, std::nullopt); },
            "Every object below the root, depth first")
        .def(
            "find", [](const SetupPtr& s, const std::string& name) { return findFirst(s, rootOf(*s), name); },
            py::arg("name"), "The first object (depth first) named NAME, or None")
        .def(
            "find_all",
            [](const SetupPtr& s, std::optional<std::string> type, std::optional<std::string> name) {
                return findAll(s, rootOf(*s), type, name);
            },
            py::arg("type") = py::none(), py::arg("name") = py::none(),
            "The objects of TYPE (or a subclass) and/or named NAME, depth first")
        .def("add", &addObject, py::arg("type"), py::arg("name") = "", py::arg("parent") = py::none(),
             "Creates an object of TYPE (see types()) as the last child of PARENT (default: the root)")
        .def("remove", &removeObject, py::arg("object"), "Deletes the object and everything below it")
        .def("__repr__", [](const SetupHandle& s) {
            return "<fgcontrol.Setup " + (s.path.isEmpty() ? std::string("(new)") : "'" + str(s.path) + "'") + ">";
        });

    m.def("load", &loadSetup, py::arg("path"), py::arg("data") = true,
          "Opens a setup: PATH.xml and, unless data=False, the .data file beside it");
    m.def(
        "types",
        [] {
            std::vector<std::string> types;
            for (const QString& t : FWSerializableFactory::instance().allTypes()) types.push_back(str(t));
            return types;
        },
        "Every registered object type, sorted");

    py::class_<ObjectHandle>(m, "Object", "An object of a setup; its parameters are its items")
        .def_property(
            "name", [](const ObjectHandle& o) { return str(o.object().name()); },
            [](const ObjectHandle& o, const py::object& v) { setParameter(o, "name", v); })
        .def_property_readonly("type", [](const ObjectHandle& o) { return str(o.object().getType()); })
        .def_property_readonly("id", [](const ObjectHandle& o) { return o.object().id(); })
        .def_property_readonly("setup", &ObjectHandle::setup)
        .def_property_readonly("parent", [](const ObjectHandle& o) { return wrap(o.setup(), o.object().parent()); })
        .def_property_readonly("children",
                               [](const ObjectHandle& o) {
                                   py::list list;
                                   for (FWSerializable* c : o.object().children()) list.append(wrap(o.setup(), c));
                                   return list;
                               })
        .def("inherits", [](const ObjectHandle& o, const std::string& type) { return o.object().inherits(qstr(type)); })
        .def("__getitem__", &getParameter, py::arg("parameter"))
        .def("__setitem__", &setParameter, py::arg("parameter"), py::arg("value"))
        .def("parameters", &parameters, "Every parameter: name -> value (SECTION/NAME where a name repeats)")
        .def(
            "find",
            [](const ObjectHandle& o, const std::string& name) { return findFirst(o.setup(), o.object(), name); },
            py::arg("name"), "The first object below this one named NAME, or None")
        .def(
            "find_all",
            [](const ObjectHandle& o, std::optional<std::string> type, std::optional<std::string> name) {
                return findAll(o.setup(), o.object(), type, name);
            },
            py::arg("type") = py::none(), py::arg("name") = py::none())
        .def("__eq__",
             [](const ObjectHandle& a, const py::object& b) {
                 if (!py::isinstance<ObjectHandle>(b)) return false;
                 const auto& other = b.cast<const ObjectHandle&>();
                 return a.setup() == other.setup() && a.id() == other.id();
             })
        .def("__hash__", [](const ObjectHandle& o) { return py::hash(py::int_(o.id())); })
        .def("__repr__", &reprOf);
}

}  // namespace Bindings
