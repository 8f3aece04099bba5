// A subcommand: its CLI11 parser and what runs once parsing succeeded.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace shrt {

struct Command {
    CLI::App* app;
    std::function<int()> run;  // returns the exit status
};

Command add_decompose_command(CLI::App& parent);
Command add_compose_command(CLI::App& parent);
Command add_inspect_command(CLI::App& parent);
Command add_rewrite_command(CLI::App& parent);
Command add_lint_command(CLI::App& parent);
Command add_bake_command(CLI::App& parent);
Command add_flatten_command(CLI::App& parent);
Command add_apply_command(CLI::App& parent);

}  // namespace shrt
