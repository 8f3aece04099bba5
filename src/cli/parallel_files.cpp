#include "cli/parallel_files.hpp"

#include <limits>

#include "cli/number_checks.hpp"

namespace shrt {

void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what) {
    app.add_option("-j,--jobs", jobs, what + " in parallel (default: the number of cores)")
        ->check(integer_check(1, std::numeric_limits<unsigned>::max(), "a positive integer"))
        ->type_name("N");
}

}  // namespace shrt
