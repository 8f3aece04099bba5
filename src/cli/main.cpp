// shrt: exact node transforms for glTF and OBJ scenes.
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "io/mapped_file.hpp"
#include "io/memory_reserve.hpp"
#include "io/platform.hpp"

// A mapped input that shrinks ends the process with the status of an unreadable input.
static_assert(shrt::kMappedFileShrankStatus == shrt::exit_bad_input);

namespace {

// CLI11 reports its own codes; the contract is 0 for help/version and 2 for usage.
int report_parse_error(CLI::App& app, const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
        app.exit(e);  // --help or --version
        return shrt::exit_ok;
    }
    std::string help = "shrt --help";
    for (CLI::App* sub : app.get_subcommands()) help = "shrt " + sub->get_name() + " --help";
    shrt::print_error("", std::string(e.what()) + " (see '" + help + "')");
    return shrt::exit_usage;
}

// CLI11 says only "A subcommand is required" for a misspelt command.
bool is_unknown_command(const CLI::App& app, std::string_view word) {
    if (word.empty() || word.front() == '-') return false;
    for (const CLI::App* sub : app.get_subcommands({})) {
        if (sub->get_name() == word) return false;
    }
    return true;
}

std::string command_list(const CLI::App& app) {
    std::string list;
    for (const CLI::App* sub : app.get_subcommands({})) list += (list.empty() ? "" : ", ") + sub->get_name();
    return list;
}

// Parses the command line and runs the command named; its exit status.
int parse_and_run(int argc, char** argv) {
    CLI::App app{"shrt: exact node transforms for glTF and OBJ scenes", "shrt"};
    app.set_version_flag("--version", "shrt " SHRT_VERSION);
    app.require_subcommand(1, 1);
    // CLI11 takes "/name" for an option on Windows, which would turn an absolute path
    // written with slashes into an unknown option. Options are "-x" and "--name" everywhere.
    // Set before the commands are added: they inherit it.
    app.allow_windows_style_options(false);
    app.footer("Run 'shrt COMMAND --help' for a command's options. Manual: man shrt.\n");

    std::vector<shrt::Command> commands = {
        shrt::add_inspect_command(app),
        shrt::add_lint_command(app),
        shrt::add_rewrite_command(app),
        shrt::add_bake_command(app),
        shrt::add_flatten_command(app),
        shrt::add_apply_command(app),
        shrt::add_decompose_command(app),
        shrt::add_compose_command(app),
    };

    if (argc > 1 && is_unknown_command(app, argv[1])) {
        shrt::print_error("", "unknown command '" + std::string(argv[1]) + "' (commands: " + command_list(app) +
                                  "; see 'shrt --help')");
        return shrt::exit_usage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return report_parse_error(app, e);
    }
    int status = shrt::exit_usage;
    for (const shrt::Command& command : commands)
        if (command.app->parsed()) status = command.run();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    shrt::keep_memory_reserve();
    shrt::platform::use_binary_standard_streams();
    int status = shrt::exit_usage;
    // Commands report bad inputs themselves; what reaches here is a lack of memory (or of a
    // thread) met where no one input can be blamed. Written files are removed as the stack
    // unwinds; a report on standard output may end short. One line and status 3 instead of
    // an abort.
    try {
        std::ios::sync_with_stdio(false);  // allocates the streams' buffers
        std::vector<std::string> args = shrt::platform::utf8_arguments(argc, argv);
        std::vector<char*> arg_pointers;
        for (std::string& a : args) arg_pointers.push_back(a.data());
        arg_pointers.push_back(nullptr);
        status = parse_and_run(static_cast<int>(args.size()), arg_pointers.data());
    } catch (const std::bad_alloc&) {
        shrt::print_error("", shrt::kOutOfMemory);
        status = shrt::exit_bad_input;
    } catch (const std::exception& e) {
        shrt::print_error("", e.what());
        status = shrt::exit_bad_input;
    }
#if defined(__SANITIZE_ADDRESS__)
    // The leak checker runs at exit: it should see every block freed or at rest.
    shrt::free_all_now();
#endif

    // A full disk or a closed pipe must not pass for success.
    errno = 0;
    std::cout.flush();
    if (!std::cout) {
        shrt::print_error("standard output", std::string("write failed") + (errno ? ": " : "") +
                                                 (errno ? std::strerror(errno) : ""));
        return std::max(status, static_cast<int>(shrt::exit_write_failed));
    }
    return status;
}
