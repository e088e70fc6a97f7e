// `convert ... OUT.fg` used to truncate OUT.fg in place: a kill during a
// large write left a damaged file. writeFgFile now replaces the file
// atomically; killed at random instants, it leaves the old or the new model.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "factorgraph/io/FgFormat.h"

namespace {

// One factor over 18 binary variables (2^18 entries, about 6 MB of text),
// every entry equal to `generation`.
DiscreteModel generationModel(int generation) {
    DiscreteModel m;
    DiscreteFactor f;
    for (int v = 0; v < 18; ++v) {
        m.variables.push_back({std::to_string(v), 2});
        f.variables.push_back(v);
    }
    f.table.assign(std::size_t(1) << 18, static_cast<double>(generation));
    m.factors.push_back(std::move(f));
    return m;
}

}  // namespace

TEST(FgWrite, KillsAtRandomInstantsLeaveTheOldOrTheNewFile) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fg-kill-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "out.fg").string();
    const auto start = std::chrono::steady_clock::now();
    writeFgFile(path, generationModel(0));
    const auto writeMicroseconds =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();
    std::mt19937 random(31);
    std::uniform_int_distribution<long> delay(0, writeMicroseconds * 3 / 2 + 1000);
    int previous = 0, replaced = 0;
    const int kills = 40;
    for (int k = 1; k <= kills; ++k) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            writeFgFile(path, generationModel(k));
            ::_exit(0);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay(random)));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        const DiscreteModel onDisk = readFgFile(path);  // throws if damaged
        ASSERT_EQ(onDisk.factors.size(), 1u);
        const int generation = static_cast<int>(onDisk.factors[0].table.front());
        ASSERT_TRUE(generation == previous || generation == k) << "kill " << k << " left generation " << generation;
        for (double v : onDisk.factors[0].table) ASSERT_EQ(v, generation);
        if (generation != previous) ++replaced;
        previous = generation;
    }
    std::filesystem::remove_all(dir);
    // Both outcomes must have occurred for the test to mean anything.
    EXPECT_GT(replaced, 0);
    EXPECT_LT(replaced, kills);
}
