#pragma once
// The exit codes of `o4a` (README.md and docs/FORMATS.md list them): who rejected the run
// does not change the code, what went wrong does.
namespace o4a::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;       // a bug in o4a (or a library): please report it
inline constexpr int kExitBadInput = 2;       // a file, option or config value was rejected
inline constexpr int kExitNumerical = 3;      // the input parsed, the numbers did not work out
inline constexpr int kExitIo = 4;             // a file could not be written, created or moved
inline constexpr int kExitInterrupted = 128;  // + the signal: 130 SIGINT, 143 SIGTERM

}  // namespace o4a::app
