#include "gui/commands/CreateTrainersCommand.h"

#include "datasources/DataModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/AbstractTrainer.h"
#include "trainers/GraphTrainer.h"

CreateTrainersCommand::CreateTrainersCommand(EditorContext* context, qint64 graphId, qint64 graphTrainerId,
                                             const QString& newGraphTrainerName, const QString& trainerType,
                                             std::vector<Trainer> trainers)
    : EditorCommand(context, QStringLiteral("Create %1 %2(s)").arg(trainers.size()).arg(trainerType)),
      graphId_(graphId), graphTrainerId_(graphTrainerId), createsGraphTrainer_(graphTrainerId == 0),
      newGraphTrainerName_(newGraphTrainerName), type_(trainerType), trainers_(std::move(trainers)) {}

std::vector<qint64> CreateTrainersCommand::objects() const {
    std::vector<qint64> ids{graphId_};
    if (graphTrainerId_) ids.push_back(graphTrainerId_);
    for (const Trainer& t : trainers_) ids.push_back(t.factorId);
    return ids;
}

void CreateTrainersCommand::redo() {
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    if (!factory.isA(type_, QStringLiteral("AbstractTrainer")) || factory.isAbstract(type_))
        throw FWError(type_.toStdString() + " is not a kind of factor trainer");
    auto* graph = find<FactorGraph>(graphId_);
    std::vector<FactorNode*> factors;
    for (const Trainer& t : trainers_) factors.push_back(find<FactorNode>(t.factorId));

    FWRoot* root = context()->root();
    GraphTrainer* graphTrainer = nullptr;
    if (createsGraphTrainer_) {
        graphTrainer = new GraphTrainer(newGraphTrainerName_, root);
        if (graphTrainerId_)
            graphTrainer->setId(graphTrainerId_);
        else
            graphTrainerId_ = graphTrainer->id();
        graphTrainer->setGraph(graph);
        const std::vector<FWSerializable*> models = root->findByType(QStringLiteral("DataModel"));
        if (models.size() == 1) graphTrainer->setDataModel(static_cast<DataModel*>(models.front()));
    } else {
        graphTrainer = find<GraphTrainer>(graphTrainerId_);
        checkNotBusy(graphTrainer);
    }

    const bool firstRedo = trainerIds_.empty();
    std::vector<FWSerializable*> made;
    try {
        for (std::size_t i = 0; i < trainers_.size(); ++i) {
            FWSerializable* object = factory.create(type_, trainers_[i].name, graphTrainer);
            if (object) made.push_back(object);
            auto* trainer = dynamic_cast<AbstractTrainer*>(object);
            if (!trainer) throw FWError("cannot create a " + type_.toStdString());
            if (firstRedo)
                trainerIds_.push_back(trainer->id());
            else
                trainer->setId(trainerIds_[i]);
            trainer->setFactor(factors[i]);
        }
    } catch (...) {
        // Nothing half-made stays behind.
        for (FWSerializable* object : made) delete object;
        if (createsGraphTrainer_) delete graphTrainer;
        if (firstRedo) trainerIds_.clear();
        throw;
    }
    graphTrainer->contentsChanged();
    root->contentsChanged();
}

void CreateTrainersCommand::undo() {
    for (auto it = trainerIds_.rbegin(); it != trainerIds_.rend(); ++it) delete find<AbstractTrainer>(*it);
    auto* graphTrainer = find<GraphTrainer>(graphTrainerId_);
    if (createsGraphTrainer_) {
        FWSerializable* selected = context()->selected();
        if (selected && (selected == graphTrainer || graphTrainer->findById(selected->id()))) context()->select(nullptr);
        delete graphTrainer;
    } else {
        graphTrainer->contentsChanged();
    }
    context()->root()->contentsChanged();
}
