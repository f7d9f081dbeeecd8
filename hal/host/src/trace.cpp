#include "hal_host/trace.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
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

TraceWriter::TraceWriter(const std::string& path, const std::vector<std::string>& columns, int precision)
    : path_(path), partial_(path + ".partial"), out_(partial_), ncols_(columns.size()) {
  if (!out_) throw std::runtime_error("cannot write trace " + partial_);
  for (size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << "\n";
  out_ << std::setprecision(precision);
}

TraceWriter::~TraceWriter() {
  if (!closed_) {
    out_.close();
    std::remove(partial_.c_str());
  }
}

void TraceWriter::row(const std::vector<double>& v) {
  for (size_t k = 0; k < ncols_; ++k) out_ << (k ? "," : "") << (k < v.size() ? v[k] : NAN);
  out_ << "\n";
}

void TraceWriter::close() {
  out_.close();
  if (!out_) throw std::runtime_error("error writing trace " + partial_);
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) throw std::runtime_error("cannot rename to " + path_);
  closed_ = true;
}

const std::vector<double>& Trace::col(const std::string& name) const {
  auto it = cols.find(name);
  if (it == cols.end()) throw std::runtime_error("trace has no column '" + name + "'");
  return it->second;
}

Trace read_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw afo::cfg::ConfigError(path, 0, "", "cannot open trace file");
  Trace t;
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line)) throw afo::cfg::ConfigError(path, 1, "", "empty trace (no header row)");
  ++lineno;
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
  while (std::getline(in, line)) {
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

}  // namespace afo::host
