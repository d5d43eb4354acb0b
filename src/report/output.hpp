// report: writing a Report out: report.md, one CSV per table, learning-curve plots (SVG and PNG
// through gnuplot) and a self-contained report.html (SVGs inline, nothing fetched when viewed).
// Everything is written into a temporary directory beside the destination and renamed into place
// at the end, so a failure leaves no half-written report.
#pragma once

#include "report/report.hpp"

#include <string>

namespace starling::report {

// True when a `gnuplot` executable is on PATH.
bool gnuplot_available();

// Checks, before any work, that out_dir can receive a report: its parent directory exists and is
// writable, and out_dir is either absent or a directory holding an earlier report (report.md),
// which is then replaced. InputError naming the problem otherwise.
void check_out_dir(const std::string& out_dir);

struct WriteDef {
  bool plots = true;  // false: no gnuplot, no images (--no-plots)
};

// What was written, for the closing message.
struct Written {
  int csv_files = 0;
  int plots = 0;  // plots (each as SVG and PNG)
};

// Writes the report into out_dir (see the header comment). SimulationError when gnuplot fails.
Written write_report(const Report& report, const std::string& out_dir, const WriteDef& def);

// Formatting, exposed for the tests: a cell as CSV writes it (reals in the shortest form that reads
// back as the same double, text quoted when needed) and as Markdown and HTML show it (reals to 3
// decimals, text as it reads).
std::string csv_cell(const Cell& c);
std::string display_cell(const Cell& c);

}  // namespace starling::report
