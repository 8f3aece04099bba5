#include "cli/parallel_files.hpp"

namespace shrt {

void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what) {
    app.add_option("-j,--jobs", jobs, what + " in parallel (default: the number of cores)")
        ->check(CLI::PositiveNumber)
        ->type_name("N");
}

}  // namespace shrt
