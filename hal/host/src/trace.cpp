#include "hal_host/trace.h"

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <stdexcept>

#include "config/config_error.h"

namespace afo::host {

const std::vector<std::string>& trace_columns() {
  static const std::vector<std::string> c = {
      "t", "omega_ref", "omega_m", "omega_hat", "theta_e", "torque_e", "torque_load", "i_a", "i_b", "i_c",
      "i_sd", "i_sq", "v_sd", "v_sq", "psi_r_hat", "rs_true", "rs_hat", "vdc", "fault",
      // beyond the fixed set
      "state", "omega_hat_obs", "torque_ref", "v_alpha", "v_beta", "i_alpha", "i_beta", "psi_r_true",
      "psi_r_model", "psi_r_ref", "rs_active", "duty_a", "duty_b", "duty_c", "eps_n", "innovation"};
  return c;
}

bool is_compressed_trace_path(const std::string& path) {
  return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
}

// zlib's gzFile writes both: compressed ("wb9") or, in transparent mode ("wbT"), the plain bytes.
struct TraceWriter::Sink {
  gzFile file = nullptr;
  bool failed = false;
  ~Sink() {
    if (file) gzclose(file);
  }
};

namespace {
constexpr size_t kBufferBytes = 1 << 16;
}

TraceWriter::TraceWriter(const std::string& path, const std::vector<std::string>& columns, int precision)
    : path_(path), partial_(path + ".partial"), sink_(new Sink), ncols_(columns.size()) {
  sink_->file = gzopen(partial_.c_str(), is_compressed_trace_path(path) ? "wb9" : "wbT");
  if (!sink_->file) throw std::runtime_error("cannot write trace " + partial_);
  for (size_t k = 0; k < columns.size(); ++k) buffer_ << (k ? "," : "") << columns[k];
  buffer_ << "\n";
  buffer_ << std::setprecision(precision);
}

TraceWriter::~TraceWriter() {
  if (!closed_) {
    if (sink_->file) gzclose(sink_->file);
    sink_->file = nullptr;
    std::remove(partial_.c_str());
  }
}

void TraceWriter::flush_buffer() {
  const std::string s = buffer_.str();
  if (!s.empty() && gzwrite(sink_->file, s.data(), static_cast<unsigned>(s.size())) != static_cast<int>(s.size()))
    sink_->failed = true;
  buffer_.str(std::string());
}

void TraceWriter::row(const std::vector<double>& v) {
  for (size_t k = 0; k < ncols_; ++k) buffer_ << (k ? "," : "") << (k < v.size() ? v[k] : NAN);
  buffer_ << "\n";
  if (static_cast<size_t>(buffer_.tellp()) > kBufferBytes) flush_buffer();
}

void TraceWriter::close() {
  flush_buffer();
  const int rc = gzclose(sink_->file);
  sink_->file = nullptr;
  if (rc != Z_OK || sink_->failed) throw std::runtime_error("error writing trace " + partial_);
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) throw std::runtime_error("cannot rename to " + path_);
  closed_ = true;
}

const std::vector<double>& Trace::col(const std::string& name) const {
  auto it = cols.find(name);
  if (it == cols.end()) throw std::runtime_error("trace has no column '" + name + "'");
  return it->second;
}

namespace {

// Lines of a plain or gzip-compressed file (zlib reads a file without the gzip header as it is).
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), file_(gzopen(path.c_str(), "rb")) {
    if (!file_) throw afo::cfg::ConfigError(path, 0, "", "cannot open trace file");
    gzbuffer(file_, 1 << 16);
  }
  ~LineReader() { gzclose(file_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its newline; false at the end. A damaged compressed stream is an
  // error at the line where it was found.
  bool next(std::string& line, int lineno) {
    line.clear();
    char buf[4096];
    while (gzgets(file_, buf, sizeof buf)) {
      line += buf;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        return true;
      }
    }
    check(lineno);
    return !line.empty();
  }

 private:
  void check(int lineno) {
    int err = Z_OK;
    const char* msg = gzerror(file_, &err);
    if (err == Z_ERRNO) throw afo::cfg::ConfigError(path_, lineno, "", std::string("cannot read trace file: ") + std::strerror(errno));
    if (err != Z_OK && err != Z_STREAM_END)
      throw afo::cfg::ConfigError(path_, lineno, "", std::string("damaged compressed trace: ") + msg);
  }
  std::string path_;
  gzFile file_;
};

}  // namespace

Trace read_trace(const std::string& path) {
  LineReader in(path);
  Trace t;
  std::string line;
  int lineno = 1;
  if (!in.next(line, lineno)) throw afo::cfg::ConfigError(path, 1, "", "empty trace (no header row)");
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ',')) {
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      while (!name.empty() && name.front() == ' ') name.erase(name.begin());
      if (name.empty()) throw afo::cfg::ConfigError(path, 1, "", "empty column name in header");
      if (t.cols.count(name)) throw afo::cfg::ConfigError(path, 1, name, "duplicate column");
      t.names.push_back(name);
      t.cols[name];
    }
  }
  while (in.next(line, lineno + 1)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    size_t k = 0;
    while (std::getline(ss, cell, ',')) {
      if (k >= t.names.size())
        throw afo::cfg::ConfigError(path, lineno, "", "more cells than header columns");
      char* end = nullptr;
      double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() && cell.find_first_not_of(" \r") != std::string::npos)
        throw afo::cfg::ConfigError(path, lineno, t.names[k], "not a number: '" + cell + "'");
      if (end == cell.c_str()) v = NAN;
      t.cols[t.names[k]].push_back(v);
      ++k;
    }
    if (k != t.names.size())
      throw afo::cfg::ConfigError(path, lineno, k < t.names.size() ? t.names[k] : "", "row has " + std::to_string(k) +
                                  " cells, header has " + std::to_string(t.names.size()));
  }
  return t;
}

void write_trace(const Trace& trace, const std::vector<std::string>& names, const std::string& path) {
  std::vector<const std::vector<double>*> cols;
  for (const std::string& n : names) cols.push_back(&trace.col(n));
  TraceWriter w(path, names);
  std::vector<double> row(names.size());
  for (size_t i = 0; i < trace.rows(); ++i) {
    for (size_t k = 0; k < cols.size(); ++k) row[k] = (*cols[k])[i];
    w.row(row);
  }
  w.close();
}

}  // namespace afo::host
