// QProcess (the end-to-end tests start the emulator) wants a
// QCoreApplication, so this suite brings its own main.
#include <QCoreApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
