#pragma once
// Trace files: CSV with one header row of named columns, SI units, mechanical speeds
// (docs/trace-columns.md). The same columns whether recorded from a board's DLOG or simulated.
// A file whose name ends in ".gz" is the same CSV text, gzip-compressed (the committed
// regression traces, tests/traces/*.csv.gz); reading recognises the compression by content.
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace afo::host {

// The columns every trace carries, in this order (the first nineteen are fixed: tools and tests select them by name).
const std::vector<std::string>& trace_columns();
constexpr size_t kFixedTraceColumns = 19;  // t .. fault: afodrive-hil --fixed-columns

// True for a path that TraceWriter compresses: it ends in ".gz".
bool is_compressed_trace_path(const std::string& path);

// Writes to PATH.partial and renames to PATH on close(): a run that fails leaves no half trace.
// PATH ending in ".gz": gzip-compressed. `row` takes the values in the order of `columns`.
class TraceWriter {
 public:
  TraceWriter(const std::string& path, const std::vector<std::string>& columns, int precision = 9);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  void row(const std::vector<double>& values);
  void close();
  const std::string& path() const { return path_; }

 private:
  struct Sink;
  void flush_buffer();
  std::string path_, partial_;
  std::unique_ptr<Sink> sink_;
  std::ostringstream buffer_;  // formatted rows not yet handed to the sink
  size_t ncols_;
  bool closed_ = false;
};

// A trace in memory: columns by name. Reading errors name the file, line and column.
struct Trace {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  size_t rows() const { return cols.empty() ? 0 : cols.begin()->second.size(); }
  const std::vector<double>& col(const std::string& name) const;
  bool has(const std::string& name) const { return cols.count(name) != 0; }
};
// Plain or gzip-compressed CSV.
Trace read_trace(const std::string& path);

// Writes the columns `names` of `trace` (each must exist) to `path`, plain or compressed by
// the name; values with up to 9 significant digits keep their text exactly.
void write_trace(const Trace& trace, const std::vector<std::string>& names, const std::string& path);

}  // namespace afo::host
