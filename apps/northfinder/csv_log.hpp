#pragma once
// The sample-level CSV of `northfinder solve` and `northfinder allan` (and what `simulate --log`
// writes): a header naming the columns, then one row per gyro sample.
//   t_s,dial_deg,pitch_deg,roll_deg,gy_dph[,gx_dph][,gz_dph][,position]
// Columns may come in any order; other columns are reported and ignored. `position` (optional, an
// integer) numbers the planned position of each sample, so that consecutive dwells at one dial
// stay apart (dsp/northfinding/sample_log.hpp).

#include <ostream>
#include <string>
#include <vector>

#include "dsp/northfinding/sample_log.hpp"

namespace nf::app {

struct CsvLog {
  dsp::SampleLog log;
  std::vector<std::string> ignored_columns;
  std::vector<int> lines;  // file line of each sample, for messages about sample i
};

// Throws InputError (file, line, column) for a missing column, a short or long row, a value that
// is not a finite number, or time that does not increase.
CsvLog read_csv_log(const std::string& path);
CsvLog parse_csv_log(const std::string& name, const std::string& text);

void write_csv_log(std::ostream& out, const dsp::SampleLog& log);

// A rate log for the Allan deviation: the column `column` (e.g. "gy_dph", in deg/h) and t_s.
struct RateColumn {
  std::vector<double> t_s;  // empty when the file has no t_s column
  std::vector<double> value;
  std::vector<double> dial_rad;  // empty when the file has no dial_deg column
};
RateColumn read_rate_column(const std::string& path, const std::string& column);

}  // namespace nf::app
