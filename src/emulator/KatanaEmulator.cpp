#include "emulator/KatanaEmulator.h"

#include "datasources/katana/KatanaKinematics.h"
#include "datasources/katana/KatanaProtocol.h"
#include "datasources/katana/KatanaWireAssumptions.h"
#include "datasources/katana/SimulatedKatana.h"
#include "emulator/EmulatorSupport.h"
#include "framework/FWError.h"

#include <poll.h>
#include <unistd.h>

#include <array>
#include <iostream>
#include <random>

using namespace EmulatorSupport;

namespace {

using KatanaProtocol::Bytes;

// Whether the `count`-th counted reply (1-based; 0 = not counted) is one
// of every `every`th.
bool isNth(long count, long every) { return count > 0 && every > 0 && count % every == 0; }

// The controller box: the simulated arm and the two motors it does not
// simulate (their targets are only remembered and reported).
class ControllerBox {
public:
    explicit ControllerBox(const KatanaEmulator::Options& options) : options_(options), random_(options.seed) {
        // A real arm has no collision filter: SerialKatana's is the one
        // that must keep it safe.
        arm_.setTableMargin(0);
        arm_.setBaseColumnRadius(0);
        arm_.setSelfClearance(0);
        lastAdvance_ = now();
    }

    // The reply to one request, faults included; empty for none (a stall).
    Bytes answer(const KatanaProtocol::Request& request, long elapsedMilliseconds) {
        advanceToNow();
        const bool counted = request.command == KatanaProtocol::readPositionsCommand ||
                             request.command == KatanaProtocol::moveMotorCommand;
        long faultCount = 0;
        if (counted) {
            ++countedRequests_;
            if (countedRequests_ >= options_.faultsFromRequest) faultCount = countedRequests_ - options_.faultsFromRequest + 1;
        }
        Bytes reply = isNth(faultCount, options_.errorReplyEvery)
                          ? KatanaProtocol::errorReply(request.command, KatanaEmulator::injectedErrorCode)
                          : carryOut(request);
        const bool stalled = options_.stallAfterMilliseconds >= 0 && elapsedMilliseconds >= options_.stallAfterMilliseconds &&
                             elapsedMilliseconds < options_.stallAfterMilliseconds + options_.stallMilliseconds;
        if (stalled) return {};
        if (options_.garbageOnlyAfterMilliseconds >= 0 && elapsedMilliseconds >= options_.garbageOnlyAfterMilliseconds) {
            for (std::uint8_t& byte : reply) byte = static_cast<std::uint8_t>(random_());
            return reply;
        }
        if (isNth(faultCount, options_.badChecksumEvery)) reply.back() ^= 0x5A;
        if (isNth(faultCount, options_.shortReplyEvery)) reply.pop_back();
        if (isNth(faultCount, options_.garbageEvery)) {
            Bytes garbage(1 + random_() % 8);
            for (std::uint8_t& byte : garbage) byte = static_cast<std::uint8_t>(random_());
            reply.insert(reply.begin(), garbage.begin(), garbage.end());
        }
        return reply;
    }

private:
    // The arm moves by the time since the last request and its encoders
    // are read (one simulated control call as long as that time).
    void advanceToNow() {
        const timespec current = now();
        const double seconds =
            double(current.tv_sec - lastAdvance_.tv_sec) + 1e-9 * double(current.tv_nsec - lastAdvance_.tv_nsec);
        if (!(seconds > 0)) return;
        arm_.setStepSeconds(seconds);
        arm_.step();
        lastAdvance_ = current;
    }

    Bytes carryOut(const KatanaProtocol::Request& request) {
        switch (request.command) {
        case KatanaWireAssumptions::handshakeCommand:
            return KatanaProtocol::handshakeReply(KatanaEmulator::firmwareMajor, KatanaEmulator::firmwareMinor);
        case KatanaProtocol::readPositionsCommand: {
            std::array<std::int16_t, KatanaProtocol::motorCount> encoders{};
            for (int j = 0; j < katana::jointCount; ++j)
                encoders[KatanaWireAssumptions::slaveIdOfJoint(j) - 1] =
                    static_cast<std::int16_t>(katana::encoderOf(j, arm_.jointAngles()[j]));
            for (int m = katana::jointCount; m < KatanaProtocol::motorCount; ++m) encoders[m] = otherMotors_[m - katana::jointCount];
            return KatanaProtocol::readPositionsReply(encoders);
        }
        case KatanaProtocol::moveMotorCommand: {
            int slaveId = 0, encoder = 0;
            if (!KatanaProtocol::decodeMoveMotor(request.payload, slaveId, encoder) || slaveId < 1 ||
                slaveId > KatanaProtocol::motorCount)
                return KatanaProtocol::errorReply(request.command, KatanaEmulator::unknownCommandErrorCode);
            for (int j = 0; j < katana::jointCount; ++j)
                if (KatanaWireAssumptions::slaveIdOfJoint(j) == slaveId) {
                    // Each motor starts at once; the move goes on from
                    // where the arm is towards the targets given so far.
                    katana::JointAngles target = arm_.isMoving() ? arm_.targetAngles() : arm_.jointAngles();
                    target[j] = katana::angleOfEncoder(j, encoder);
                    arm_.moveTo(target);
                    return KatanaProtocol::moveMotorReply(slaveId);
                }
            otherMotors_[slaveId - 1 - katana::jointCount] = static_cast<std::int16_t>(encoder);
            return KatanaProtocol::moveMotorReply(slaveId);
        }
        default:
            return KatanaProtocol::errorReply(request.command, KatanaEmulator::unknownCommandErrorCode);
        }
    }

    const KatanaEmulator::Options& options_;
    SimulatedKatana arm_;
    std::array<std::int16_t, KatanaProtocol::motorCount - katana::jointCount> otherMotors_{};
    std::mt19937_64 random_;
    timespec lastAdvance_{};
    long countedRequests_ = 0;
};

}  // namespace

std::string KatanaEmulator::usage() {
    return "usage: fgcontrol-katana-emulator [options]\n"
           "Opens a pseudo-terminal that speaks the Katana 300's serial protocol (docs/serial-protocol.md),\n"
           "driven by a simulated Katana 6M180 in real time, and prints the slave device path on stdout.\n"
           "  --link PATH              also create the symlink PATH to the slave device\n"
           "  --reply-delay-ms D       send each reply D ms after its request (default 40, as a real call)\n"
           "  --garbage-every N        put 1..8 random bytes before every Nth reply to N or C\n"
           "  --bad-crc-every N        corrupt the checksum of every Nth reply to N or C\n"
           "  --short-reply-every N    leave the last byte off every Nth reply to N or C\n"
           "  --error-every N          send an error reply instead of every Nth reply to N or C\n"
           "  --faults-from-request K  count those faults from the Kth request to N or C on (default 1)\n"
           "  --garbage-after-ms T     from T ms after the start on, random bytes instead of every reply\n"
           "  --stall-after-ms T       leave requests unanswered from T ms after the start ...\n"
           "  --stall-ms D             ... for D ms (the arm keeps moving)\n"
           "  --exit-after-ms T        end after T ms: the device disappears\n"
           "  --seed S                 seed of the random bytes\n"
           "  --help                   this text\n"
           "SIGTERM and SIGINT end it cleanly (the symlink is removed).\n";
}

bool KatanaEmulator::parseArguments(int argc, char** argv, Options& options, std::string& message,
                                    bool& helpRequested) {
    return parseOptions(argc, argv,
                        {{"--link", textOption(options.linkPath)},
                         {"--reply-delay-ms", numberOption(options.replyDelayMilliseconds)},
                         {"--garbage-every", numberOption(options.garbageEvery)},
                         {"--bad-crc-every", numberOption(options.badChecksumEvery)},
                         {"--short-reply-every", numberOption(options.shortReplyEvery)},
                         {"--error-every", numberOption(options.errorReplyEvery)},
                         {"--faults-from-request", numberOption(options.faultsFromRequest, 1)},
                         {"--garbage-after-ms", numberOption(options.garbageOnlyAfterMilliseconds)},
                         {"--stall-after-ms", numberOption(options.stallAfterMilliseconds)},
                         {"--stall-ms", numberOption(options.stallMilliseconds)},
                         {"--exit-after-ms", numberOption(options.exitAfterMilliseconds)},
                         {"--seed", numberOption(options.seed)}},
                        usage(), message, helpRequested);
}

KatanaEmulator::KatanaEmulator(const Options& options) : options_(options) {}

int KatanaEmulator::run() {
    installTerminationHandlers();
    PseudoTerminal terminal;
    std::string problem;
    if (!terminal.open(options_.linkPath, problem)) {
        std::cerr << "fgcontrol-katana-emulator: " << problem << "\n";
        return 1;
    }
    const int master = terminal.master();
    std::cout << terminal.slavePath() << std::endl;

    try {
        ControllerBox box(options_);
        KatanaProtocol::RequestDecoder requests;
        const timespec start = now();
        while (!terminationRequested()) {
            const long elapsed = millisecondsBetween(start, now());
            if (options_.exitAfterMilliseconds >= 0 && elapsed >= options_.exitAfterMilliseconds) break;
            // Short waits: the exit time and a signal are noticed promptly.
            pollfd ready{master, POLLIN, 0};
            if (::poll(&ready, 1, 10) <= 0 || !(ready.revents & POLLIN)) continue;
            std::uint8_t incoming[256];
            ssize_t got;
            while ((got = ::read(master, incoming, sizeof incoming)) > 0)
                requests.feed(incoming, static_cast<std::size_t>(got));
            KatanaProtocol::Request request;
            while (requests.next(request)) {
                // The call takes its time on the arm, and the arm moves meanwhile.
                if (!sleepUntil(addNanoseconds(now(), options_.replyDelayMilliseconds * 1000000L))) break;
                const Bytes reply = box.answer(request, millisecondsBetween(start, now()));
                if (reply.empty()) continue;
                const ssize_t written = ::write(master, reply.data(), reply.size());
                // A client that does not read fills the line's buffer; like
                // the controller box, drop what does not fit.
                (void)written;
            }
        }
    } catch (const FWError& e) {
        std::cerr << "fgcontrol-katana-emulator: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
