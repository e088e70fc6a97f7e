#include "datasources/DataVariable.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <set>

namespace {

constexpr double pi = 3.14159265358979323846;

TEST(SimulatedPendulum, EnergyDecreasesWithFrictionAndNoMotor) {
    SimulatedPendulum p;
    p.setState(120, 0);
    double previous = p.mechanicalEnergy();
    const double initial = previous;
    for (int i = 0; i < 100; ++i) {  // 5 s
        p.step();
        const double e = p.mechanicalEnergy();
        ASSERT_LE(e, previous + 1e-12) << "step " << i;
        previous = e;
    }
    EXPECT_LT(previous, 0.2 * initial);
}

TEST(SimulatedPendulum, EnergyIsConservedWithoutFriction) {
    SimulatedPendulum p;
    p.setViscousFriction(0);
    p.setCoulombFriction(0);
    p.setState(150, 0);
    const double initial = p.mechanicalEnergy();
    for (int i = 0; i < 100; ++i) p.step();
    EXPECT_NEAR(p.mechanicalEnergy(), initial, 1e-5 * initial);  // RK4 at 1 ms
}

TEST(SimulatedPendulum, ConstantTorqueSettlesWhereMotorTorqueBalancesGravity) {
    for (double command : {0.5, -0.3, 0.6}) {  // up to 0.65: beyond, 0.15 u > m g l and it spins
        SimulatedPendulum p;
        p.setCoulombFriction(0);  // a Coulomb term widens the equilibrium to a band
        p.setMotorCommand(command);
        for (int i = 0; i < 400; ++i) p.step();  // 20 s
        // τ u = m g l sin θ
        double expected = std::asin(p.motorTorque() * command / p.gravityTorque()) * 180 / pi;
        if (expected < 0) expected += 360;
        EXPECT_NEAR(p.angleDegrees(), expected, 0.05) << "command " << command;
        EXPECT_NEAR(p.speedDegreesPerSecond(), 0, 0.05);
    }
    // With Coulomb friction it stops within the band asin((τu ± c) / mgl).
    SimulatedPendulum p;
    p.setMotorCommand(0.5);
    for (int i = 0; i < 400; ++i) p.step();
    const double low = std::asin((p.motorTorque() * 0.5 - p.coulombFriction()) / p.gravityTorque()) * 180 / pi;
    const double high = std::asin((p.motorTorque() * 0.5 + p.coulombFriction()) / p.gravityTorque()) * 180 / pi;
    EXPECT_GE(p.angleDegrees(), low - 0.05);
    EXPECT_LE(p.angleDegrees(), high + 0.05);
}

TEST(SimulatedPendulum, MotorCanHoldAnyAngleAndHighGravityCannot) {
    SimulatedPendulum p;
    EXPECT_GT(p.motorTorque(), p.gravityTorque() + p.coulombFriction());
    p.setGravity(1.6 * 9.81);  // the high-gravity variant of experiment (f)
    EXPECT_LT(p.motorTorque(), p.gravityTorque());
}

TEST(SimulatedPendulum, ExplorationIsReproducibleAndVisitsEveryMotorBin) {
    SimulatedPendulum a, b, c;
    a.setExplorationSeed(42);
    b.setExplorationSeed(42);
    c.setExplorationSeed(43);
    EXPECT_EQ(a.explore(2000), 2000);
    EXPECT_EQ(b.explore(2000), 2000);
    EXPECT_EQ(c.explore(2000), 2000);
    EXPECT_EQ(a.trace(), b.trace());
    EXPECT_NE(a.trace(), c.trace());
    EXPECT_FALSE(a.isRecording());  // exploration records whatever the switch says

    std::set<int> bins;
    int changes = 0;
    for (int step = 0; step < a.recordedSteps(); ++step) {
        const double m = a.recorded(step, PendulumBaseModel::MotorColumn);
        const int bin = PendulumBaseModel::motorBinOf(m, a.explorationMotorBins());
        EXPECT_NEAR(PendulumBaseModel::motorCommandOfBin(bin, a.explorationMotorBins()), m, 1e-12);
        bins.insert(bin);
        if (step > 0 && m != a.recorded(step - 1, PendulumBaseModel::MotorColumn)) ++changes;
    }
    EXPECT_EQ(static_cast<int>(bins.size()), a.explorationMotorBins());
    // Changes happen with probability 0.1 per step (sometimes to the same bin).
    EXPECT_GT(changes, 120);
    EXPECT_LT(changes, 220);
}

TEST(SimulatedPendulum, ExplorationPrefersLessExploredCommands) {
    SimulatedPendulum p;
    p.setExplorationChangeProbability(1.0);  // a choice every step
    p.setExplorationAngleBins(1);
    p.setExplorationSpeedBins(1);
    p.explore(1300);
    // With 1/(1+n) weights, the counts of the 13 commands stay close together.
    int lowest = 1 << 30, highest = 0;
    for (int bin = 0; bin < p.explorationMotorBins(); ++bin) {
        const int n = p.explorationVisits(0, 0, bin);
        lowest = std::min(lowest, n);
        highest = std::max(highest, n);
    }
    EXPECT_GT(lowest, 60);
    EXPECT_LT(highest, 140);
}

TEST(SimulatedPendulum, LatencyDelaysTheEffectBy20To80Milliseconds) {
    SimulatedPendulum p;
    p.setSimulateLatency(true);
    p.setNoiseSeed(5);
    double shortest = 1, longest = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const double command = trial % 2 ? 1.0 : -1.0;
        p.setMotorCommand(command);
        const double start = p.simulatedSeconds();
        int ms = 0;
        while (p.appliedMotorCommand() != command && ms < 200) {
            p.advance(0.001);
            ++ms;
        }
        const double delay = p.simulatedSeconds() - start;
        EXPECT_GE(delay, 0.020 - 1e-9);
        EXPECT_LE(delay, 0.081 + 1e-9);
        shortest = std::min(shortest, delay);
        longest = std::max(longest, delay);
    }
    EXPECT_LT(shortest, 0.03);  // spread over the whole range
    EXPECT_GT(longest, 0.07);

    SimulatedPendulum immediate;
    immediate.setMotorCommand(0.7);
    EXPECT_EQ(immediate.appliedMotorCommand(), 0.7);
}

TEST(SimulatedPendulum, AngleResolutionQuantisesTo007Degrees) {
    SimulatedPendulum p;
    p.setSimulateAngleResolution(true);
    p.setMotorCommand(0.4);
    bool offGrid = false;
    SimulatedPendulum reference;
    reference.setMotorCommand(0.4);
    for (int i = 0; i < 40; ++i) {
        p.step();
        reference.step();
        const double q = p.currentObservation().angleDegrees / 0.07;
        ASSERT_NEAR(q, std::round(q), 1e-6);
        EXPECT_NEAR(p.currentObservation().angleDegrees, reference.currentObservation().angleDegrees, 0.035 + 1e-9);
        const double r = reference.currentObservation().angleDegrees / 0.07;
        if (std::abs(r - std::round(r)) > 1e-3) offGrid = true;
    }
    EXPECT_TRUE(offGrid);
}

TEST(SimulatedPendulum, ReadoutJitterSamplesWithin5MillisecondsOfTheNominalTime) {
    SimulatedPendulum p;
    p.setSimulateReadoutJitter(true);
    p.setMotorCommand(1.0);
    for (int i = 1; i <= 40; ++i) {
        p.step();
        EXPECT_LE(std::abs(p.simulatedSeconds() - i * p.stepSeconds()), 0.005 + 1e-9);
    }
}

TEST(SimulatedPendulum, RecordsObservationWithTheCommandAppliedAfterIt) {
    SimulatedPendulum p;
    p.setRecording(true);
    p.setState(30, 0);
    p.setMotorCommand(0.5);
    p.step();
    p.setMotorCommand(-0.5);
    p.step();
    ASSERT_EQ(p.recordedSteps(), 2);
    EXPECT_DOUBLE_EQ(p.recorded(0, PendulumBaseModel::AngleColumn), 30);
    EXPECT_DOUBLE_EQ(p.recorded(0, PendulumBaseModel::MotorColumn), 0.5);
    EXPECT_DOUBLE_EQ(p.recorded(1, PendulumBaseModel::MotorColumn), -0.5);
    p.setMotorCommand(5);
    EXPECT_EQ(p.motorCommand(), 1.0);
}

TEST(SimulatedPendulum, StandardVariables) {
    SimulatedPendulum p;
    const auto v = p.createStandardVariables(12, 9, 13);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0]->name(), "A");
    EXPECT_TRUE(v[0]->circular());
    EXPECT_EQ(v[1]->maximum(), p.maximumSpeed());
    EXPECT_NEAR(v[2]->centre(0), -1, 1e-12);
    EXPECT_NEAR(v[2]->centre(6), 0, 1e-12);
    EXPECT_NEAR(v[2]->centre(12), 1, 1e-12);
    EXPECT_EQ(v[3]->name(), "A+1");
    EXPECT_EQ(v[3]->timeShift(), 4);  // 0.2 s / 0.05 s
    p.setFutureShiftSeconds(0.5);
    EXPECT_EQ(v[3]->timeShift(), 10);
    EXPECT_EQ(p.createStandardVariables(36, 11, 21).size(), 4u);
    EXPECT_EQ(p.variables().size(), 4u);  // reconfigured, not duplicated
    EXPECT_EQ(v[0]->states(), 36);
    EXPECT_THROW(p.createStandardVariables(1, 9, 13), FWError);
    p.explore(30);
    p.selectDataPoint(0);
    EXPECT_DOUBLE_EQ(v[3]->value(), p.recorded(10, PendulumBaseModel::AngleColumn));
}

TEST(SimulatedPendulum, MeaninglessParametersAreClearErrors) {
    SimulatedPendulum p;
    try {
        p.setInertia(0);
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("inertia"), std::string::npos) << e.what();
    }
    EXPECT_THROW(p.setLatencyRange(0.1, 0.05), FWError);
    EXPECT_THROW(p.setState(std::nan(""), 0), FWError);
    EXPECT_THROW(p.setFutureShiftSeconds(0), FWError);
    p.step();  // nothing was taken over
}

// Every setter of the simulation and of the exploration refuses a bad value
// at once, naming the object and the parameter in one line, and keeps the
// old value: the pendulum then runs exactly as one that was never touched.
TEST(SimulatedPendulum, SettersRefuseBadValuesAtOnceNamingTheObject) {
    SimulatedPendulum p("sim");
    const std::string object = "object " + std::to_string(p.id()) + " (SimulatedPendulum)";
    struct Case {
        const char* parameter;
        std::function<void()> set;
    };
    const double nan = std::nan("");
    const Case cases[] = {
        {"gravity", [&] { p.setGravity(-1); }},
        {"bladeMass", [&] { p.setBladeMass(0); }},
        {"centreOfMassDistance", [&] { p.setCentreOfMassDistance(-0.1); }},
        {"inertia", [&] { p.setInertia(nan); }},
        {"motorTorque", [&] { p.setMotorTorque(HUGE_VAL); }},
        {"motorTimeConstant", [&] { p.setMotorTimeConstant(-0.01); }},
        {"viscousFriction", [&] { p.setViscousFriction(-1); }},
        {"coulombFriction", [&] { p.setCoulombFriction(nan); }},
        {"updatesPerStep", [&] { p.setUpdatesPerStep(0); }},
        {"latencyMinimumSeconds", [&] { p.setLatencyRange(-0.01, 0.05); }},
        {"latencyMaximumSeconds", [&] { p.setLatencyRange(0.1, 0.05); }},
        {"readoutJitterSeconds", [&] { p.setReadoutJitterSeconds(0.025); }},  // half the 50 ms step
        {"readoutJitterSeconds", [&] { p.setReadoutJitterSeconds(-0.001); }},
        {"angleResolutionDegrees", [&] { p.setAngleResolutionDegrees(0); }},
        {"explorationChangeProbability", [&] { p.setExplorationChangeProbability(1.5); }},
        {"explorationChangeProbability", [&] { p.setExplorationChangeProbability(nan); }},
        {"explorationAngleBins", [&] { p.setExplorationAngleBins(0); }},
        {"explorationSpeedBins", [&] { p.setExplorationSpeedBins(-2); }},
        {"explorationMotorBins", [&] { p.setExplorationMotorBins(1); }},
        {"timeStepsUsedForTraining", [&] { p.setTimeStepsUsedForTraining(-1); }},
    };
    for (const Case& c : cases) {
        std::string m = "(no error)";
        try {
            c.set();
        } catch (const FWError& e) {
            m = e.what();
        }
        EXPECT_NE(m.find(object), std::string::npos) << m;
        EXPECT_NE(m.find("parameter '" + std::string(c.parameter) + "'"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    SimulatedPendulum untouched;
    EXPECT_EQ(p.inertia(), untouched.inertia());
    EXPECT_EQ(p.latencyMinimumSeconds(), untouched.latencyMinimumSeconds());
    EXPECT_EQ(p.latencyMaximumSeconds(), untouched.latencyMaximumSeconds());
    EXPECT_EQ(p.explorationMotorBins(), untouched.explorationMotorBins());
    p.setState(60, 0);
    untouched.setState(60, 0);
    for (int i = 0; i < 20; ++i) {
        p.step();
        untouched.step();
    }
    EXPECT_EQ(p.angleDegrees(), untouched.angleDegrees());
    EXPECT_EQ(p.speedDegreesPerSecond(), untouched.speedDegreesPerSecond());
}

// The jitter must stay below half a data step; the step can shrink after
// the jitter was set, and the next step says so.
TEST(SimulatedPendulum, AJitterTheDataStepOutgrewStopsTheNextStep) {
    SimulatedPendulum p;
    p.setReadoutJitterSeconds(0.02);
    p.step();
    p.setStepSeconds(0.02);
    try {
        p.step();
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("parameter 'readoutJitterSeconds'"), std::string::npos) << e.what();
    }
}

}  // namespace
