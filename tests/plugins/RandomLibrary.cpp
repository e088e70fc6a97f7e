// An ordinary shared library, no plugin: refused for having no metadata.
int fgcTestRandomLibraryAnswer() { return 42; }
