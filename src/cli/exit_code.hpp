// Exit statuses of CLI.md; with several inputs the highest one met wins.
#pragma once

namespace shrt {

enum ExitCode : int {
    exit_ok = 0,
    exit_findings = 1,       // lint findings at or above --fail-on
    exit_usage = 2,          // unknown option, bad value, missing argument
    exit_bad_input = 3,      // an input could not be read, parsed, or is invalid
    exit_write_failed = 4,   // an output could not be written
};

}  // namespace shrt
