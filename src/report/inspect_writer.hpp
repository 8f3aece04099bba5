// A file's inspect report written into the output: a large file's rows made in blocks on
// several threads and written in order, each block freed once written, and the text the
// rows were read from given back as they are made.
#pragma once

#include "report/inspect_output.hpp"
#include "text/output_buffer.hpp"

namespace shrt {

// `jobs`: a command's -j (0: one thread per core).
void write_inspect_report(InspectReport& report, const InspectedFile& file, OutputBuffer& out, unsigned jobs);

}  // namespace shrt
