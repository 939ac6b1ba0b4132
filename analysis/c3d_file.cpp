#include "analysis/c3d_file.h"

#include "analysis/format.h"
#include "engine/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace agewalk {

namespace {

enum class Processor { Intel, Dec, Mips };

// The file's numbers in its processor's format.
struct Reader {
  const std::string& bytes;
  const std::string& name;
  Processor cpu = Processor::Intel;

  [[noreturn]] void fail(const std::string& what) const { throw LoadError(name, "", what); }
  void need(std::size_t at, std::size_t n) const {
    if (at > bytes.size() || n > bytes.size() - at)
      fail("ends inside a record (byte " + std::to_string(at) + " of " + std::to_string(bytes.size()) + ")");
  }
  unsigned u8(std::size_t at) const {
    need(at, 1);
    return static_cast<unsigned char>(bytes[at]);
  }
  int s8(std::size_t at) const { return static_cast<signed char>(u8(at)); }
  unsigned u16(std::size_t at) const {
    return cpu == Processor::Mips ? (u8(at) << 8) | u8(at + 1) : u8(at) | (u8(at + 1) << 8);
  }
  int i16(std::size_t at) const { return static_cast<int16_t>(static_cast<uint16_t>(u16(at))); }
  double f32(std::size_t at) const {
    need(at, 4);
    const unsigned b0 = u8(at), b1 = u8(at + 1), b2 = u8(at + 2), b3 = u8(at + 3);
    uint32_t u;
    if (cpu == Processor::Intel) u = b0 | (b1 << 8) | (b2 << 16) | (b3 << 24);
    else if (cpu == Processor::Mips) u = b3 | (b2 << 8) | (b1 << 16) | (b0 << 24);
    else u = (b1 << 24) | (b0 << 16) | (b3 << 8) | b2;  // DEC (VAX F): words swapped, 4 times the IEEE value
    float f;
    std::memcpy(&f, &u, 4);
    return cpu == Processor::Dec ? f / 4.0 : f;
  }
};

}  // namespace

const C3dParameter* C3dFile::parameter(const std::string& key) const {
  const auto it = parameters.find(key);
  return it == parameters.end() ? nullptr : &it->second;
}

std::string C3dFile::string_parameter(const std::string& key) const {
  const C3dParameter* p = parameter(key);
  return p && !p->strings.empty() ? p->strings.front() : std::string();
}

int C3dFile::force_platforms() const {
  const C3dParameter* p = parameter("FORCE_PLATFORM:USED");
  return p && !p->numbers.empty() ? static_cast<int>(p->numbers.front()) : 0;
}

std::vector<int> C3dFile::force_platform_types() const {
  std::vector<int> out;
  const C3dParameter* p = parameter("FORCE_PLATFORM:TYPE");
  const int n = force_platforms();
  if (p)
    for (int k = 0; k < n && k < static_cast<int>(p->numbers.size()); ++k) out.push_back(static_cast<int>(p->numbers[static_cast<std::size_t>(k)]));
  return out;
}

double C3dFile::metres_per_unit() const {
  std::string u = units;
  for (char& ch : u) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return u == "m" ? 1.0 : u == "cm" ? 0.01 : 0.001;
}

std::string C3dFile::manufacturer() const {
  std::string company = string_parameter("MANUFACTURER:COMPANY"), software = string_parameter("MANUFACTURER:SOFTWARE");
  if (!software.empty() && software != company) company += company.empty() ? software : " (" + software + ")";
  return company;
}

std::string bare_label(const std::string& label) {
  const auto colon = label.rfind(':');
  return colon == std::string::npos ? label : label.substr(colon + 1);
}

C3dFile read_c3d_file(const std::string& bytes, const std::string& name) {
  Reader r{bytes, name};
  if (bytes.size() < 1024) r.fail("is not a C3D file: shorter than a header and a parameter block (" + std::to_string(bytes.size()) + " bytes)");
  if (r.u8(1) != 0x50) r.fail("is not a C3D file: its second byte is not the C3D key 0x50");
  if (r.u8(0) < 2) r.fail("names parameter block " + std::to_string(r.u8(0)) + ", before the header's end");
  const std::size_t param_at = (static_cast<std::size_t>(r.u8(0)) - 1) * 512;
  C3dFile c;
  switch (r.u8(param_at + 3)) {
    case 84: r.cpu = Processor::Intel, c.processor = "Intel"; break;
    case 85: r.cpu = Processor::Dec, c.processor = "DEC"; break;
    case 86: r.cpu = Processor::Mips, c.processor = "SGI/MIPS"; break;
    default: r.fail("names processor type " + std::to_string(r.u8(param_at + 3)) + " (allowed: 84 Intel, 85 DEC, 86 SGI/MIPS)");
  }
  // The header.
  c.points = static_cast<int>(r.u16(2));
  const unsigned analog_per_frame = r.u16(4);
  c.first_frame = static_cast<int>(r.u16(6));
  const unsigned last_frame = r.u16(8);
  const double scale = r.f32(12);
  const unsigned data_block = r.u16(16);
  c.point_rate = r.f32(20);
  c.float_data = scale < 0;
  c.point_scale = std::fabs(scale);
  if (data_block < 2) r.fail("puts its data in block " + std::to_string(data_block) + ", inside the header");

  // The parameters: groups (negative id) and parameters of a group (its id), each record pointing to the next.
  std::map<int, std::string> groups;
  std::vector<std::pair<int, std::pair<std::string, C3dParameter>>> pending;
  std::size_t at = param_at + 4;
  for (int records = 0; records < 1000000; ++records) {
    if (at + 2 > bytes.size()) break;
    const int name_len = std::abs(r.s8(at));
    const int id = r.s8(at + 1);
    if (name_len == 0 || id == 0) break;
    r.need(at + 2, static_cast<std::size_t>(name_len));
    std::string pname = bytes.substr(at + 2, static_cast<std::size_t>(name_len));
    const std::size_t off_at = at + 2 + static_cast<std::size_t>(name_len);
    const unsigned next = r.u16(off_at);
    if (id < 0) {
      groups[-id] = pname;
    } else {
      C3dParameter p;
      p.type = r.s8(off_at + 2);
      const unsigned nd = r.u8(off_at + 3);
      std::size_t count = 1;
      for (unsigned k = 0; k < nd; ++k) {
        p.dims.push_back(static_cast<int>(r.u8(off_at + 4 + k)));
        count *= static_cast<std::size_t>(p.dims.back());
      }
      const std::size_t data_at = off_at + 4 + nd;
      if (p.type == -1) {
        const std::size_t row = p.dims.empty() ? 1 : static_cast<std::size_t>(p.dims[0]);
        r.need(data_at, count);
        for (std::size_t k = 0; row > 0 && k < count / row; ++k) {
          std::string v = bytes.substr(data_at + k * row, row);
          while (!v.empty() && (v.back() == ' ' || v.back() == '\0')) v.pop_back();
          p.strings.push_back(v);
        }
      } else if (p.type == 1 || p.type == 2 || p.type == 4) {
        const std::size_t size = static_cast<std::size_t>(p.type);
        r.need(data_at, count * size);
        for (std::size_t k = 0; k < count; ++k) {
          const std::size_t q = data_at + k * size;
          p.numbers.push_back(p.type == 1 ? r.u8(q) : p.type == 2 ? r.i16(q) : r.f32(q));
        }
      } else {
        r.fail("has parameter " + pname + " of unknown type " + std::to_string(p.type));
      }
      pending.push_back({id, {pname, p}});
    }
    if (next == 0) break;
    at = off_at + next;
  }
  for (auto& [gid, np] : pending) {
    const auto g = groups.find(gid);
    c.parameters[(g == groups.end() ? "GROUP" + std::to_string(gid) : g->second) + ":" + np.first] = std::move(np.second);
  }

  // Labels: LABELS, then LABELS2, LABELS3, ... (255 to a parameter).
  for (int k = 1; k < 100; ++k) {
    const C3dParameter* p = c.parameter(k == 1 ? "POINT:LABELS" : "POINT:LABELS" + std::to_string(k));
    if (!p) break;
    for (const std::string& s : p->strings) c.labels.push_back(s);
  }
  c.labels.resize(static_cast<std::size_t>(c.points));
  c.units = c.string_parameter("POINT:UNITS");
  if (const C3dParameter* p = c.parameter("ANALOG:LABELS")) c.analog_labels = p->strings;
  if (const C3dParameter* p = c.parameter("ANALOG:UNITS")) c.analog_units = p->strings;
  if (const C3dParameter* p = c.parameter("ANALOG:USED"); p && !p->numbers.empty()) c.analog_channels = static_cast<int>(p->numbers.front());
  if (const C3dParameter* p = c.parameter("ANALOG:RATE"); p && !p->numbers.empty()) c.analog_rate = p->numbers.front();
  else if (c.analog_channels > 0 && analog_per_frame > 0) c.analog_rate = c.point_rate * analog_per_frame / c.analog_channels;

  // Frames: the header's 16-bit count, or past 65,535 frames TRIAL:ACTUAL_END_FIELD (two 16-bit words) or a
  // float POINT:FRAMES.
  std::size_t frames = last_frame >= static_cast<unsigned>(c.first_frame) ? last_frame - static_cast<unsigned>(c.first_frame) + 1 : 0;
  if (const C3dParameter* p = c.parameter("POINT:FRAMES"); p && !p->numbers.empty()) {
    const double v = p->numbers.front();
    const double n = p->type == 2 && v < 0 ? v + 65536 : v;
    if (n > static_cast<double>(frames)) frames = static_cast<std::size_t>(n);
  }
  const C3dParameter* start = c.parameter("TRIAL:ACTUAL_START_FIELD");
  const C3dParameter* end = c.parameter("TRIAL:ACTUAL_END_FIELD");
  if (start && end && start->numbers.size() >= 2 && end->numbers.size() >= 2) {
    auto word32 = [](const C3dParameter* q) {
      return static_cast<std::size_t>(static_cast<uint16_t>(static_cast<int16_t>(q->numbers[0]))) |
             (static_cast<std::size_t>(static_cast<uint16_t>(static_cast<int16_t>(q->numbers[1]))) << 16);
    };
    const std::size_t s = word32(start), e = word32(end);
    if (e >= s && e - s + 1 > frames) frames = e - s + 1;
  }
  c.frames = c.frames_announced = frames;

  // Events: EVENT:TIMES holds (minutes, seconds) pairs.
  if (const C3dParameter* t = c.parameter("EVENT:TIMES")) {
    const C3dParameter* ctx = c.parameter("EVENT:CONTEXTS");
    const C3dParameter* lab = c.parameter("EVENT:LABELS");
    const std::size_t n = t->numbers.size() / 2;
    for (std::size_t k = 0; k < n; ++k) {
      C3dEvent e;
      e.time = 60.0 * t->numbers[2 * k] + t->numbers[2 * k + 1];
      if (ctx && k < ctx->strings.size()) e.context = ctx->strings[k];
      if (lab && k < lab->strings.size()) e.label = lab->strings[k];
      c.events.push_back(e);
    }
  }

  // The data: per frame the points (x, y, z, residual word), then the analog samples.
  const std::size_t word = c.float_data ? 4 : 2;
  const std::size_t per_frame = (4 * static_cast<std::size_t>(c.points) + analog_per_frame) * word;
  const std::size_t data_at = (static_cast<std::size_t>(data_block) - 1) * 512;
  if (data_at > bytes.size()) r.fail("puts its data at block " + std::to_string(data_block) + ", past its end");
  const std::size_t whole = per_frame > 0 ? (bytes.size() - data_at) / per_frame : frames;
  if (whole < frames) {
    if (whole == 0) r.fail("holds no complete frame of data (" + std::to_string(frames) + " announced)");
    frames = whole;  // a file cut short: the frames it holds (labs' files often end early by a block)
    c.frames = frames;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.positions.assign(frames, std::vector<std::array<double, 3>>(static_cast<std::size_t>(c.points), {nan, nan, nan}));
  for (std::size_t f = 0; f < frames; ++f) {
    std::size_t q = data_at + f * per_frame;
    for (int k = 0; k < c.points; ++k, q += 4 * word) {
      auto value = [&](std::size_t i) { return c.float_data ? r.f32(q + i * word) : r.i16(q + i * word) * c.point_scale; };
      // The residual word: below 0, the point was not seen in this frame.
      const double residual = c.float_data ? r.f32(q + 3 * word) : r.i16(q + 3 * word);
      if (residual < 0) continue;
      c.positions[f][static_cast<std::size_t>(k)] = {value(0), value(1), value(2)};
    }
  }
  // The analog samples after the points of each frame, channel by channel.
  const auto channels = static_cast<std::size_t>(std::max(c.analog_channels, 0));
  if (channels > 0 && analog_per_frame >= channels) {
    c.analog_per_frame = static_cast<int>(analog_per_frame / channels);
    c.analog_labels.resize(channels);
    c.analog_units.resize(channels);
    auto per_channel = [&](const char* key, double fallback) {
      std::vector<double> v(channels, fallback);
      if (const C3dParameter* p = c.parameter(std::string("ANALOG:") + key))
        for (std::size_t k = 0; k < channels && k < p->numbers.size(); ++k) v[k] = p->numbers[k];
      return v;
    };
    const std::vector<double> offset = per_channel("OFFSET", 0.0), ch_scale = per_channel("SCALE", 1.0);
    const C3dParameter* gen = c.parameter("ANALOG:GEN_SCALE");
    const double gen_scale = gen && !gen->numbers.empty() ? gen->numbers.front() : 1.0;
    // Integer data: signed words unless ANALOG:FORMAT says UNSIGNED (then the offsets are in 0..65535).
    const bool unsigned_words = c.string_parameter("ANALOG:FORMAT") == "UNSIGNED";
    const std::size_t samples = static_cast<std::size_t>(c.analog_per_frame);
    c.analog.assign(frames * samples, std::vector<double>(channels, 0.0));
    for (std::size_t f = 0; f < frames; ++f) {
      std::size_t q = data_at + f * per_frame + 4 * static_cast<std::size_t>(c.points) * word;
      for (std::size_t s = 0; s < samples; ++s)
        for (std::size_t k = 0; k < channels; ++k, q += word) {
          double raw = c.float_data ? r.f32(q) : r.i16(q);
          if (!c.float_data && unsigned_words && raw < 0) raw += 65536;
          // Offsets are integers stored as signed words; an unsigned file's offsets are unsigned too.
          double off = offset[k];
          if (unsigned_words && off < 0) off += 65536;
          c.analog[f * samples + s][k] = (raw - off) * ch_scale[k] * gen_scale;
        }
    }
  }
  return c;
}

std::vector<ForcePlate> force_plates(const C3dFile& c, const std::string& name) {
  std::vector<ForcePlate> out;
  const int used = c.force_platforms();
  if (used <= 0) return out;
  auto fail = [&](const std::string& what) { throw LoadError(name, "FORCE_PLATFORM", what); };
  const std::vector<int> types = c.force_platform_types();
  const C3dParameter* corners = c.parameter("FORCE_PLATFORM:CORNERS");
  const C3dParameter* origin = c.parameter("FORCE_PLATFORM:ORIGIN");
  const C3dParameter* channel = c.parameter("FORCE_PLATFORM:CHANNEL");
  if (!corners || corners->numbers.size() < static_cast<std::size_t>(12 * used)) fail("has no CORNERS for its " + std::to_string(used) + " plates");
  if (!origin || origin->numbers.size() < static_cast<std::size_t>(3 * used)) fail("has no ORIGIN for its " + std::to_string(used) + " plates");
  if (!channel || channel->dims.empty()) fail("has no CHANNEL for its plates");
  const auto rows = static_cast<std::size_t>(channel->dims[0]);
  const C3dParameter* cal = c.parameter("FORCE_PLATFORM:CAL_MATRIX");
  for (int p = 0; p < used; ++p) {
    ForcePlate plate;
    plate.type = static_cast<std::size_t>(p) < types.size() ? types[static_cast<std::size_t>(p)] : 0;
    const std::size_t inputs = plate.type == 3 ? 8 : 6;
    if (plate.type != 2 && plate.type != 3 && plate.type != 4)
      fail("plate " + std::to_string(p + 1) + " is of type " + std::to_string(plate.type) + " (read: 2, 3 and 4)");
    if (rows < inputs) fail("CHANNEL has " + std::to_string(rows) + " channels a plate; type " + std::to_string(plate.type) + " needs " + std::to_string(inputs));
    for (std::size_t k = 0; k < 4; ++k)
      for (std::size_t a = 0; a < 3; ++a) plate.corners[k][a] = corners->numbers[12 * static_cast<std::size_t>(p) + 3 * k + a];
    for (std::size_t a = 0; a < 3; ++a) plate.origin[a] = origin->numbers[3 * static_cast<std::size_t>(p) + a];
    if (channel->numbers.size() < rows * static_cast<std::size_t>(p + 1)) fail("CHANNEL has no row for plate " + std::to_string(p + 1));
    std::vector<std::size_t> ch(inputs);
    for (std::size_t k = 0; k < inputs; ++k) {
      const double n = channel->numbers[rows * static_cast<std::size_t>(p) + k];
      if (n < 1 || n > c.analog_channels) fail("CHANNEL of plate " + std::to_string(p + 1) + " names analog channel " + format_number("%g", n) + " of " + std::to_string(c.analog_channels));
      ch[k] = static_cast<std::size_t>(n) - 1;
    }
    std::vector<double> m(36, 0.0);
    if (plate.type == 4) {
      if (!cal || cal->numbers.size() < 36 * static_cast<std::size_t>(p + 1)) fail("plate " + std::to_string(p + 1) + " is of type 4 without its CAL_MATRIX");
      std::copy_n(cal->numbers.begin() + 36 * p, 36, m.begin());  // column by column, as C3D stores [6, 6]
    }
    // The plate's axes in the lab.
    auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
    auto unit = [&](std::array<double, 3> v) {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!(n > 0)) fail("plate " + std::to_string(p + 1) + " has corners that span no area");
      for (double& x : v) x /= n;
      return v;
    };
    const auto& C = plate.corners;
    const std::array<double, 3> ex = unit(sub(C[0], C[1])), ey0 = unit(sub(C[0], C[3]));
    const std::array<double, 3> ez = unit({ex[1] * ey0[2] - ex[2] * ey0[1], ex[2] * ey0[0] - ex[0] * ey0[2], ex[0] * ey0[1] - ex[1] * ey0[0]});
    const std::array<double, 3> ey = {ez[1] * ex[2] - ez[2] * ex[1], ez[2] * ex[0] - ez[0] * ex[2], ez[0] * ex[1] - ez[1] * ex[0]};
    std::array<double, 3> centre{};
    for (const auto& k : C)
      for (std::size_t a = 0; a < 3; ++a) centre[a] += 0.25 * k[a];
    auto to_lab = [&](double x, double y, double z) {
      return std::array<double, 3>{x * ex[0] + y * ey[0] + z * ez[0], x * ex[1] + y * ey[1] + z * ez[1], x * ex[2] + y * ey[2] + z * ez[2]};
    };
    const double h = plate.origin[2];  // the surface, from the measurement origin along the plate's z
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const std::vector<double>& sample : c.analog) {
      double F[3], M[3];
      if (plate.type == 3) {
        const double a = plate.origin[0], b = plate.origin[1];
        const double fx12 = sample[ch[0]], fx34 = sample[ch[1]], fy14 = sample[ch[2]], fy23 = sample[ch[3]];
        const double fz1 = sample[ch[4]], fz2 = sample[ch[5]], fz3 = sample[ch[6]], fz4 = sample[ch[7]];
        F[0] = fx12 + fx34, F[1] = fy14 + fy23, F[2] = fz1 + fz2 + fz3 + fz4;
        M[0] = b * (fz1 + fz2 - fz3 - fz4), M[1] = a * (-fz1 + fz2 + fz3 - fz4), M[2] = b * (-fx12 + fx34) + a * (fy14 - fy23);
        // Kistler's moments are about the sensors' plane; the surface is az0 above it (ORIGIN z): as type 2
        // with the origin in that plane.
      } else {
        double v[6];
        for (std::size_t k = 0; k < 6; ++k) v[k] = sample[ch[k]];
        if (plate.type == 4) {
          double w[6];
          for (std::size_t row = 0; row < 6; ++row) {
            w[row] = 0;
            for (std::size_t col = 0; col < 6; ++col) w[row] += m[col * 6 + row] * v[col];
          }
          std::copy(w, w + 6, v);
        }
        F[0] = v[0], F[1] = v[1], F[2] = v[2], M[0] = v[3], M[1] = v[4], M[2] = v[5];
      }
      // The force acts at the centre of pressure p on the surface (z = h): M = p x F + (0, 0, Tz) (the same
      // point whichever way the force and the moments are signed).
      const bool loaded = std::fabs(F[2]) >= 10.0;
      const double px = loaded ? (h * F[0] - M[1]) / F[2] : nan, py = loaded ? (M[0] + h * F[1]) / F[2] : nan;
      const double tz = loaded ? M[2] - (px * F[1] - py * F[0]) : 0.0;
      // (px, py) is from the measurement origin, which is the surface centre less ORIGIN; a Kistler plate's
      // moments are about its centre (its ORIGIN holds the sensors' offsets a, b and the surface's az0).
      const bool centred = plate.type == 3;
      const std::array<double, 3> d = to_lab(px - (centred ? 0.0 : plate.origin[0]), py - (centred ? 0.0 : plate.origin[1]), 0.0);
      // The channels, in the plate's axes (z into the floor), read as the ground's force on the body: the
      // Qualisys sample's plates read upward under a standing foot and backward at heel strike this way.
      plate.force.push_back(to_lab(F[0], F[1], F[2]));
      plate.cop.push_back(loaded ? std::array<double, 3>{centre[0] + d[0], centre[1] + d[1], centre[2] + d[2]}
                                 : std::array<double, 3>{nan, nan, nan});
      plate.free_moment.push_back(-tz);  // about the plate's normal out of the floor (-z)
    }
    out.push_back(std::move(plate));
  }
  return out;
}

}  // namespace agewalk
