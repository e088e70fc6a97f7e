#pragma once

#include "framework/FWError.h"

#include <memory>
#include <string>

namespace LibSerial {
class SerialPort;
}

// Opening and closing a serial device (libserial 1.0) the way every
// FGControl device needs it: exclusive, raw 8N1, non-blocking reads, and a
// precise one-line FWError for each common mistake. SerialPendulum and
// SerialKatana share it.
namespace SerialLine {

// Whether libserial can set `baud`, and the list of rates it can (for a
// message).
bool isSupportedBaudRate(int baud);
std::string supportedBaudRates();

// What a message calls the device: "serial device '/dev/ttyUSB0'".
std::string describe(const std::string& path);

// Opens and locks `path` (TIOCEXCL and flock, so that a second program
// cannot take half the bytes), makes reads non-blocking (they drain what has
// arrived and never block a step clock), configures 8N1 raw without flow
// control at `baud` (isSupportedBaudRate) and flushes what was buffered
// before. Throws FWError at `where` for a missing device (the message adds
// `pluggedInHint`, e.g. "is the pendulum plugged in?"), a busy one, denied
// permission or a file that is not a serial port.
std::unique_ptr<LibSerial::SerialPort> open(const std::string& path, int baud, const std::string& pluggedInHint,
                                            const FWError::Location& where);

// Closes and destroys the port, also when the device is already gone (then
// libserial's own close fails and would throw again from its destructor).
void release(std::unique_ptr<LibSerial::SerialPort>& port);

}  // namespace SerialLine
