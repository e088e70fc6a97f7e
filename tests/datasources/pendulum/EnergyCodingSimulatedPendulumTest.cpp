#include "datasources/pendulum/EnergyCodingSimulatedPendulumModel.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <functional>
#include <set>
#include <string>

namespace {

constexpr double pi = 3.14159265358979323846;

// The speed the model settles at for command u at angle θ (the fixed point
// of s' = 0): (motor / speed coefficient) · v(u) − g sin θ.
double settledSpeed(const EnergyCodingSimulatedPendulumModel& p, double command, double angleDegrees) {
    return p.motorCoefficient() / p.speedCoefficient() * p.maximumSpeedAtMc1500() * command -
           p.gravityCoefficient() * std::sin(angleDegrees * pi / 180);
}

TEST(EnergyCodingSimulatedPendulum, DefaultsAreFigure24sParameters) {
    EnergyCodingSimulatedPendulumModel p;
    EXPECT_EQ(p.getType(), QStringLiteral("EnergyCodingSimulatedPendulumModel"));
    EXPECT_EQ(p.gravityCoefficient(), 20);
    EXPECT_EQ(p.speedCoefficient(), 10.1);
    EXPECT_EQ(p.motorCoefficient(), 10.01);
    EXPECT_EQ(p.speedToAngleCoefficient(), 20.178);
    EXPECT_EQ(p.timeConstant(), 0.0003);
    EXPECT_EQ(p.updatesPerStep(), 25);
    EXPECT_EQ(p.maximumSpeedAtMc1500(), 100);
    EXPECT_EQ(p.speedBoundary(), 100);
    // S of the standard variables covers every speed the model can reach.
    EXPECT_NEAR(p.maximumSpeed(), 100 * p.degreesPerSecondPerSpeedUnit(), 1e-9);
}

TEST(EnergyCodingSimulatedPendulum, FigureTwoFoursStateIsAtTheModelsFixedPoint) {
    // Fig. 2.4 shows angle 82.2165, speed 86.9361, motor command 1613.596
    // (mc; u = mc / 1500). The model's settled speed for that angle and
    // command is within 0.2 units of it; its response time is then what
    // keeps the lag so small while gravity changes s* by ~12 units/s.
    EnergyCodingSimulatedPendulumModel p;
    EXPECT_NEAR(settledSpeed(p, 1613.596 / 1500, 82.2165), 86.9361, 0.2);
}

TEST(EnergyCodingSimulatedPendulum, ASmallConstantCommandHoldsTheBladeWhereMotorBalancesGravity) {
    for (double command : {0.1, -0.15}) {
        EnergyCodingSimulatedPendulumModel p;
        p.setMotorCommand(command);
        for (int i = 0; i < 400; ++i) p.step();  // 20 s
        // 0 = (m / k) v(u) − g sin θ
        double expected = std::asin(p.motorCoefficient() / p.speedCoefficient() * p.maximumSpeedAtMc1500() *
                                    command / p.gravityCoefficient()) * 180 / pi;
        if (expected < 0) expected += 360;
        EXPECT_NEAR(p.angleDegrees(), expected, 0.05) << "command " << command;
        EXPECT_NEAR(p.speedUnits(), 0, 1e-3);
    }
}

TEST(EnergyCodingSimulatedPendulum, FullCommandSpinsAtTheSpeedMotorAndGravityAllow) {
    EnergyCodingSimulatedPendulumModel p;
    p.setMotorCommand(1);
    for (int i = 0; i < 200; ++i) p.step();
    // Spinning, the speed chases its fixed point, which gravity moves by
    // ±g around the circle; it lags behind, but never leaves that band.
    const double lowest = settledSpeed(p, 1, 90), highest = settledSpeed(p, 1, 270);
    for (int i = 0; i < 100; ++i) {
        p.step();
        ASSERT_GE(p.speedUnits(), lowest) << "step " << i;
        ASSERT_LE(p.speedUnits(), std::min(highest, p.speedBoundary())) << "step " << i;
    }
    // Without gravity, it settles exactly (motor / speed coefficient) · 100.
    p.setGravityCoefficient(0);
    for (int i = 0; i < 200; ++i) p.step();
    EXPECT_NEAR(p.speedUnits(), 10.01 / 10.1 * 100, 1e-4);
    // The speed boundary clamps it.
    p.setSpeedBoundary(50);
    EXPECT_EQ(p.speedUnits(), 50);
    p.step();
    EXPECT_EQ(p.speedUnits(), 50);
}

TEST(EnergyCodingSimulatedPendulum, ObservationsAreInDegreesPerSecond) {
    EnergyCodingSimulatedPendulumModel p;
    p.setGravityCoefficient(0);
    p.setMotorCommand(60 / settledSpeed(p, 1, 0));  // holds the speed at 60 units
    p.setState(10, 60);
    const auto o = p.currentObservation();
    EXPECT_EQ(o.angleDegrees, 10);
    // One speed unit: 20.178 · 25 · 0.0003 degrees per 50 ms step.
    EXPECT_NEAR(o.speedDegreesPerSecond, 60 * 20.178 * 25 * 0.0003 / 0.05, 1e-9);
    // And the blade moves by that much in one step.
    p.step();
    EXPECT_NEAR(p.angleDegrees() - 10, o.speedDegreesPerSecond * 0.05, 1e-9);
}

TEST(EnergyCodingSimulatedPendulum, TheDerivedTopSpeedJustCarriesTheUnpoweredBladeOverTheTop) {
    EnergyCodingSimulatedPendulumModel p;
    const double top = p.speedSufficientToReachTop();
    ASSERT_TRUE(std::isfinite(top));
    // With Fig. 2.4's values it lies above the speed boundary, as Fig. 2.4's
    // own 190.178 does: the blade cannot swing over the top, only be driven.
    EXPECT_GT(top, p.speedBoundary());
    p.setSpeedBoundary(1e8);
    auto highestAngle = [&](double start) {
        p.setState(0, start);
        double highest = 0;
        for (int i = 0; i < 40; ++i) {
            p.step();
            const double a = p.angleDegrees();
            if (a > 180) return 360.0;  // over the top
            highest = std::max(highest, a);
        }
        return highest;
    };
    EXPECT_EQ(highestAngle(top * 1.01), 360.0);
    EXPECT_LT(highestAngle(top * 0.99), 180.0);
    EXPECT_GT(highestAngle(top * 0.99), 150.0);
}

TEST(EnergyCodingSimulatedPendulum, RestartsHangingStillAndExploresLikeEveryPendulum) {
    EnergyCodingSimulatedPendulumModel p;
    p.setState(200, 30);
    p.setMotorCommand(0.4);
    EXPECT_TRUE(p.restartAtRest());
    EXPECT_EQ(p.angleDegrees(), 0);
    EXPECT_EQ(p.speedUnits(), 0);
    EXPECT_EQ(p.motorCommand(), 0);

    p.createStandardVariables(12, 9, 13);
    ASSERT_EQ(p.explore(2000), 2000);
    std::set<int> anglesVisited;
    for (int i = 0; i < p.recordedSteps(); ++i)
        anglesVisited.insert(static_cast<int>(p.recorded(i, PendulumBaseModel::AngleColumn) / 30));
    EXPECT_EQ(anglesVisited.size(), 12u) << "the exploration reaches every 30-degree sector";
}

TEST(EnergyCodingSimulatedPendulum, BadParametersAreRefusedNamingTheParameter) {
    EnergyCodingSimulatedPendulumModel p("ecs");
    auto refused = [&](const std::function<void()>& set, const std::string& parameter) {
        try {
            set();
            ADD_FAILURE() << parameter << " accepted";
        } catch (const FWError& e) {
            EXPECT_NE(std::string(e.what()).find("'" + parameter + "'"), std::string::npos) << e.what();
        }
    };
    refused([&] { p.setGravityCoefficient(-1); }, "gravityCoefficient");
    refused([&] { p.setSpeedCoefficient(std::nan("")); }, "speedCoefficient");
    refused([&] { p.setSpeedCoefficient(0); }, "speedCoefficient");
    refused([&] { p.setSpeedResponseSeconds(-0.1); }, "speedResponseSeconds");
    refused([&] { p.setTimeConstant(0); }, "timeConstant");
    refused([&] { p.setSpeedToAngleCoefficient(-2); }, "speedToAngleCoefficient");
    refused([&] { p.setUpdatesPerStep(0); }, "updatesPerStep");
    refused([&] { p.setSpeedBoundary(0); }, "speedBoundary");
    refused([&] { p.setState(std::nan(""), 0); }, "angle");
    EXPECT_EQ(p.gravityCoefficient(), 20);
    EXPECT_EQ(p.timeConstant(), 0.0003);
    EXPECT_EQ(p.updatesPerStep(), 25);
}

TEST(EnergyCodingSimulatedPendulum, SavesAndReloadsParametersStateAndTrace) {
    FWRoot root;
    auto* p = new EnergyCodingSimulatedPendulumModel("pendulum", &root);
    p->setGravityCoefficient(35);
    p->setUpdatesPerStep(30);
    p->setSpeedBoundary(80);
    p->createStandardVariables(12, 9, 13);
    p->explore(100);
    p->setMotorCommand(0.25);
    const QByteArray xml = FWSetupFile::toXml(root);
    const QByteArray data = FWSetupFile::toData(root);
    std::unique_ptr<FWRoot> copy = FWSetupFile::fromXml(xml, "pendulum.xml");
    FWSetupFile::dataFromBytes(*copy, data, "pendulum.data");
    auto* q = dynamic_cast<EnergyCodingSimulatedPendulumModel*>(copy->findByName("pendulum"));
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(FWSetupFile::toXml(*copy), xml);
    EXPECT_EQ(q->gravityCoefficient(), 35);
    EXPECT_EQ(q->updatesPerStep(), 30);
    EXPECT_EQ(q->speedBoundary(), 80);
    EXPECT_EQ(q->angleDegrees(), p->angleDegrees());
    EXPECT_EQ(q->speedUnits(), p->speedUnits());
    EXPECT_EQ(q->motorCommand(), 0.25);
    EXPECT_EQ(q->trace(), p->trace());
    // Both continue identically.
    p->step();
    q->step();
    EXPECT_EQ(q->angleDegrees(), p->angleDegrees());
}

}  // namespace
