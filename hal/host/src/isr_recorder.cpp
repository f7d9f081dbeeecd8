#include "hal_host/isr_recorder.h"

#include <fstream>
#include <stdexcept>

namespace afo::host {

namespace {

using afo::pil::IsrInput;
using afo::pil::IsrOutput;

// HostHal seen through the firmware's HAL interface, keeping what the ISR read and wrote.
class RecordingHal {
 public:
  RecordingHal(HostHal& hal, IsrInput& in) : hal_(hal), in_(in) {}
  afo::hal::AdcFrame read_adc() {
    in_.adc = hal_.read_adc();
    return in_.adc;
  }
  uint32_t read_encoder() {
    in_.encoder = hal_.read_encoder();
    return in_.encoder;
  }
  void write_pwm(const afo::hal::PwmCommand& c) {
    pwm_ = c;
    hal_.write_pwm(c);
  }
  void dlog(const afo::hal::DlogRecord& r) { hal_.dlog(r); }
  uint16_t pwm_period_counts() const { return hal_.pwm_period_counts(); }
  uint32_t timer_ticks() { return hal_.timer_ticks(); }
  const afo::hal::PwmCommand& pwm() const { return pwm_; }

 private:
  HostHal& hal_;
  IsrInput& in_;
  afo::hal::PwmCommand pwm_{{0, 0, 0}, false};
};

void put_words(std::ofstream& f, const uint32_t* w, int32_t n) {
  for (int32_t k = 0; k < n; ++k) {
    const char b[4] = {static_cast<char>(w[k] & 0xFF), static_cast<char>((w[k] >> 8) & 0xFF),
                       static_cast<char>((w[k] >> 16) & 0xFF), static_cast<char>((w[k] >> 24) & 0xFF)};
    f.write(b, 4);
  }
}
bool get_words(std::ifstream& f, uint32_t* w, int32_t n) {
  for (int32_t k = 0; k < n; ++k) {
    unsigned char b[4];
    if (!f.read(reinterpret_cast<char*>(b), 4)) return false;
    w[k] = static_cast<uint32_t>(b[0]) | (static_cast<uint32_t>(b[1]) << 8) | (static_cast<uint32_t>(b[2]) << 16) |
           (static_cast<uint32_t>(b[3]) << 24);
  }
  return true;
}
template <class Record, class Visit>
void put_record(std::ofstream& f, Record r, Visit visit) {
  uint32_t w[afo::pil::kMaxRecordWords];
  afo::pil::WordWriter writer(w);
  visit(writer, r);
  put_words(f, w, writer.words());
}
template <class Record, class Visit>
bool get_record(std::ifstream& f, Record& r, int32_t words, Visit visit) {
  uint32_t w[afo::pil::kMaxRecordWords];
  if (!get_words(f, w, words)) return false;
  afo::pil::WordReader reader(w);
  visit(reader, r);
  return true;
}
auto visit_config = [](auto& v, afo::fw::DriveConfig& c) { afo::pil::visit_config(v, c); };
auto visit_input = [](auto& v, IsrInput& r) { afo::pil::visit_input(v, r); };
auto visit_output = [](auto& v, IsrOutput& o) { afo::pil::visit_output(v, o); };

std::runtime_error file_error(const std::string& path, const std::string& what) {
  return std::runtime_error(path + ": " + what);
}

}  // namespace

template <class Sim>
IsrRecording record_isrs_impl(Sim& sim, uint64_t periods) {
  // The target runs the product firmware only: a study's research options cannot be replayed.
  auto* drive = sim.drive().product();
  if (drive == nullptr)
    throw std::runtime_error(sim.scenario().source_file + ": research options of the estimator (gain_design, rs_law, "
                             "order) do not exist on target; a PIL recording needs the product's");
  auto& product = *drive;
  IsrRecording rec;
  rec.config = sim.scenario().drive;
  rec.dlog_prescaler = sim.scenario().dlog_prescaler;
  rec.inputs.reserve(periods);
  rec.outputs.reserve(periods);
  for (uint64_t k = 0; k < periods; ++k) {
    IsrInput in{};
    in.encoder = sim.plant().encoder_count();  // what the ISR would read (sensorless never does)
    in.command = sim.command_at(sim.plant().time());
    RecordingHal hal(sim.hal(), in);
    product.on_pwm_interrupt(hal, in.command);
    rec.inputs.push_back(in);
    rec.outputs.push_back(afo::pil::make_output(sim.drive().state(), hal.pwm()));
    sim.hal().advance_plant();
  }
  return rec;
}

IsrRecording record_isrs(HilSimulation& sim, uint64_t periods) { return record_isrs_impl(sim, periods); }
IsrRecording record_isrs(FixedHilSimulation& sim, uint64_t periods) { return record_isrs_impl(sim, periods); }

void write_recording(const std::string& path, const IsrRecording& r) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open for writing");
  const uint32_t head[4] = {afo::pil::kInputMagic, static_cast<uint32_t>(afo::pil::kVersion),
                            static_cast<uint32_t>(r.inputs.size()), static_cast<uint32_t>(r.dlog_prescaler)};
  put_words(f, head, 4);
  put_record(f, r.config, visit_config);
  for (const IsrInput& in : r.inputs) put_record(f, in, visit_input);
  if (!f) throw file_error(path, "write failed");
}

IsrRecording read_recording(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open");
  uint32_t head[4];
  if (!get_words(f, head, 4) || head[0] != afo::pil::kInputMagic) throw file_error(path, "not a PIL recording");
  if (head[1] != static_cast<uint32_t>(afo::pil::kVersion)) throw file_error(path, "unsupported version");
  IsrRecording r;
  r.dlog_prescaler = static_cast<int32_t>(head[3]);
  if (!get_record(f, r.config, afo::pil::config_words(), visit_config)) throw file_error(path, "truncated header");
  r.inputs.resize(head[2]);
  for (IsrInput& in : r.inputs)
    if (!get_record(f, in, afo::pil::input_words(), visit_input)) throw file_error(path, "truncated records");
  return r;
}

void write_outputs(const std::string& path, const std::vector<IsrOutput>& outputs) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open for writing");
  const uint32_t head[3] = {afo::pil::kOutputMagic, static_cast<uint32_t>(afo::pil::kVersion),
                            static_cast<uint32_t>(outputs.size())};
  put_words(f, head, 3);
  for (const IsrOutput& o : outputs) put_record(f, o, visit_output);
  if (!f) throw file_error(path, "write failed");
}

ReplayOutputs read_outputs(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open");
  uint32_t head[3];
  if (!get_words(f, head, 3) || head[0] != afo::pil::kOutputMagic) throw file_error(path, "not a PIL output file");
  ReplayOutputs r;
  r.outputs.reserve(head[2]);
  for (uint32_t k = 0; k < head[2]; ++k) {
    IsrOutput o{};
    if (!get_record(f, o, afo::pil::output_words(), visit_output)) break;  // a failed replay stops early
    r.outputs.push_back(o);
  }
  uint32_t t[afo::pil::kTrailerWords];
  if (r.outputs.size() == head[2] && get_words(f, t, afo::pil::kTrailerWords) && t[0] == afo::pil::kTrailerMagic) {
    r.has_trailer = true;
    r.stack_used_bytes = t[1];
    r.max_ticks = t[2];
    r.total_ticks = t[3];
    r.calibration_empty = t[4];
    r.calibration_loop = t[5];
  }
  return r;
}

std::vector<uint32_t> comparable_words(const IsrOutput& o) {
  IsrOutput c = o;
  c.cost_ticks = 0;
  c.isr_ticks = 0;  // each side's own clock
  std::vector<uint32_t> w(afo::pil::kMaxRecordWords);
  afo::pil::WordWriter writer(w.data());
  afo::pil::visit_output(writer, c);
  w.resize(static_cast<size_t>(writer.words()));
  return w;
}

}  // namespace afo::host
