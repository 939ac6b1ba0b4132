#include "analysis/kinetics.h"

#include <algorithm>
#include <memory>
#include <type_traits>
#include <cmath>

namespace agewalk {

namespace {

// d/dt by central differences, one-sided at the ends.
template <class T>
std::vector<T> derivative(const std::vector<T>& x, double rate) {
  const std::size_t n = x.size();
  std::vector<T> d(n, T(0));
  if (n < 2) return d;
  d[0] = (x[1] - x[0]) * rate;
  d[n - 1] = (x[n - 1] - x[n - 2]) * rate;
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) * (0.5 * rate);
  return d;
}

}  // namespace

namespace {

// Second-order Butterworth (bilinear transform, pre-warped), to be run forward then backward: zero lag,
// fourth order. The cutoff is corrected for the double pass (Winter 2009, 3.4.4.3), so that -3 dB falls on it.
struct Butterworth {
  double rate, cutoff, a0, a1, a2, b1, b2;
  Butterworth(double rate_hz, double cutoff_hz) : rate(rate_hz), cutoff(cutoff_hz) {
    const double corrected = cutoff_hz / std::pow(std::sqrt(2.0) - 1.0, 0.25);
    const double w = std::tan(M_PI * std::min(corrected, 0.45 * rate_hz) / rate_hz);
    const double k1 = std::sqrt(2.0) * w, k2 = w * w;
    a0 = k2 / (1 + k1 + k2), a1 = 2 * a0, a2 = a0;
    b1 = 2 * a0 * (1 / k2 - 1), b2 = 1 - (a0 + a1 + a2 + b1);
  }
  // Samples of reflection before the series (about one period of the cutoff).
  std::size_t pad(std::size_t n) const { return std::min<std::size_t>(n - 1, static_cast<std::size_t>(rate / cutoff)); }
};

// The filter of low_pass() over `frames` frames of `channels` interleaved values each (frame-major), in
// place: the channels run side by side through each step of the recursion, which a single series cannot.
// Built for the baseline and for AVX2, as solve_both_planes() below.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void low_pass_interleaved(double* data, std::size_t frames, std::size_t channels, double rate, double cutoff_hz) {
  const std::size_t n = frames, c = channels;
  if (cutoff_hz <= 0 || n < 4 || cutoff_hz >= 0.5 * rate || c == 0) return;
  const Butterworth b(rate, cutoff_hz);
  const double a0 = b.a0, a1 = b.a1, a2 = b.a2, b1 = b.b1, b2 = b.b2;
  // Padded with a reflection of the first samples, so that the start does not ring.
  const std::size_t pad = b.pad(n);
  // Uninitialised: every element is written before it is read (a zeroed vector would be filled twice).
  const std::unique_ptr<double[]> in_store(new double[(n + pad) * c]), out_store(new double[(n + pad) * c]);
  double* in = in_store.get();
  double* out = out_store.get();
  auto pass = [&](bool backwards) {
    // Frame i of the series in the direction of the pass.
    auto at = [&](std::size_t i) { return data + (backwards ? n - 1 - i : i) * c; };
    for (std::size_t i = 0; i < pad; ++i) {
      const double* first = at(0);
      const double* mirror = at(pad - i);
      for (std::size_t k = 0; k < c; ++k) in[i * c + k] = 2.0 * first[k] - mirror[k];
    }
    for (std::size_t i = 0; i < n; ++i) std::copy(at(i), at(i) + c, in + (pad + i) * c);
    std::copy(in, in + 2 * c, out);
    for (std::size_t i = 2; i < n + pad; ++i) {
      const double* x0 = &in[i * c];
      const double* x1 = x0 - c;
      const double* x2 = x1 - c;
      double* y0 = &out[i * c];
      const double* y1 = y0 - c;
      const double* y2 = y1 - c;
      for (std::size_t k = 0; k < c; ++k) y0[k] = a0 * x0[k] + a1 * x1[k] + a2 * x2[k] + b1 * y1[k] + b2 * y2[k];
    }
    for (std::size_t i = 0; i < n; ++i) std::copy(out + (pad + i) * c, out + (pad + i + 1) * c, at(i));
  };
  pass(false);
  pass(true);
}

}  // namespace

template <class T>
std::vector<T> low_pass(const std::vector<T>& x, double rate, double cutoff_hz) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, glm::dvec2> || std::is_same_v<T, glm::dvec3>);
  const std::size_t n = x.size();
  if (cutoff_hz <= 0 || n < 4 || cutoff_hz >= 0.5 * rate) return x;
  const Butterworth b(rate, cutoff_hz);
  auto pass = [&](std::vector<T>& y) {
    // Padded with a reflection of the first samples, so that the start does not ring.
    const std::size_t pad = b.pad(n);
    std::vector<T> in;
    in.reserve(n + pad);
    for (std::size_t i = pad; i >= 1; --i) in.push_back(2.0 * y[0] - y[i]);
    in.insert(in.end(), y.begin(), y.end());
    std::vector<T> out(in.size());
    out[0] = in[0];
    out[1] = in[1];
    for (std::size_t i = 2; i < in.size(); ++i)
      out[i] = b.a0 * in[i] + b.a1 * in[i - 1] + b.a2 * in[i - 2] + b.b1 * out[i - 1] + b.b2 * out[i - 2];
    std::copy(out.begin() + static_cast<std::ptrdiff_t>(pad), out.end(), y.begin());
  };
  std::vector<T> y = x;
  pass(y);
  std::reverse(y.begin(), y.end());
  pass(y);
  std::reverse(y.begin(), y.end());
  return y;
}

template std::vector<double> low_pass(const std::vector<double>&, double, double);
template std::vector<glm::dvec2> low_pass(const std::vector<glm::dvec2>&, double, double);
template std::vector<glm::dvec3> low_pass(const std::vector<glm::dvec3>&, double, double);

namespace {

// The leg's dynamics in both planes at once: sagittal (x forward, y up; rotation about z) and frontal (z,
// y; rotation about x, counter-clockwise seen from behind). The two share the vertical force, so one pass
// of the Newton-Euler chain gives both; each plane's numbers are exactly what the planar solution gives.
// joint(q, i): joint q (hip, knee, ankle, toe) at frame i; force(i) and at(i): the ground's force on the
// foot and its point of application.
struct BothPlanes {
  LegDynamics sagittal, frontal;  // frontal: the hip's and the knee's moments only (what is reported)
};

// The solution itself, on the columns leg_dynamics() below gathered: the joints (hip, knee, ankle, toe) per
// coordinate in columns 0-11, the ground's force and its point in 24-29, the rest scratch. The frames run
// side by side in the vector registers. Every derivative is derivative()'s (central differences, one-sided
// at the ends), so the numbers are the same. Built twice, for the x86-64 baseline and for AVX2 (four frames
// a step instead of two; picked when the program loads, by its CPU; no fused multiply-add, so the same
// numbers either way).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void solve_both_planes(std::size_t n, double rate, double* store, const std::array<LegSegment, 3>& seg, double g,
                       BothPlanes& out) {
  LegDynamics& S = out.sagittal;
  auto column = [&](std::size_t c) { return store + c * n; };
  double *j[3][4], *v[3][4];  // [coordinate][joint]
  for (std::size_t q = 0; q < 4; ++q)
    for (std::size_t c = 0; c < 3; ++c) j[c][q] = column(4 * c + q), v[c][q] = column(12 + 4 * c + q);
  const double *fx = column(24), *fy = column(25), *fz = column(26), *ax = column(27), *ay = column(28), *az = column(29);
  const double half = 0.5 * rate;
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t q = 0; q < 4; ++q) {
      const double* x = j[c][q];
      double* d = v[c][q];
      if (n == 1) {  // one frame: nothing moves
        d[0] = 0;
        continue;
      }
      d[0] = (x[1] - x[0]) * rate;
      for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) * half;
      d[n - 1] = (x[n - 1] - x[n - 2]) * rate;
    }
  // Segments from proximal to distal end: thigh hip->knee, shank knee->ankle, foot ankle->toe. Each
  // segment's angular velocity in each plane from its direction there and that direction's rate of change
  // (the angle's derivative, without the angle: no arc tangent per frame and nothing to unwrap).
  double* omega[2][3] = {{S.thigh_omega.data(), S.shank_omega.data(), S.foot_omega.data()}, {column(30), column(31), column(32)}};
  auto spin = [&](std::size_t s, std::size_t i, std::size_t lo, std::size_t hi, double h) {
    const double ux = j[0][s + 1][i] - j[0][s][i], uy = j[1][s + 1][i] - j[1][s][i], uz = j[2][s + 1][i] - j[2][s][i];
    const double dx = ((j[0][s + 1][hi] - j[0][s][hi]) - (j[0][s + 1][lo] - j[0][s][lo])) * h;
    const double dy = ((j[1][s + 1][hi] - j[1][s][hi]) - (j[1][s + 1][lo] - j[1][s][lo])) * h;
    const double dz = ((j[2][s + 1][hi] - j[2][s][hi]) - (j[2][s + 1][lo] - j[2][s][lo])) * h;
    omega[0][s][i] = (ux * dy - uy * dx) / std::max(ux * ux + uy * uy, 1e-12);
    omega[1][s][i] = (uz * dy - uy * dz) / std::max(uz * uz + uy * uy, 1e-12);
  };
  for (std::size_t s = 0; s < 3; ++s) {
    if (n == 1) {
      spin(s, 0, 0, 0, 0.0);
      continue;
    }
    spin(s, 0, 0, 1, rate);
#pragma omp simd
    for (std::size_t i = 1; i < n - 1; ++i) spin(s, i, i - 1, i + 1, half);
    spin(s, n - 1, n - 2, n - 1, rate);
  }
  double* result[2][3] = {{S.hip.data(), S.knee.data(), S.ankle.data()}, {out.frontal.hip.data(), out.frontal.knee.data(), column(33)}};
  // Frame i, given its derivatives' neighbours (lo, hi) and their factor: derivative() again.
  auto frame = [&](std::size_t i, std::size_t lo, std::size_t hi, double h) {
    double acc[3][4];
#pragma GCC unroll 4
    for (std::size_t q = 0; q < 4; ++q)
      for (std::size_t c = 0; c < 3; ++c) acc[c][q] = (v[c][q][hi] - v[c][q][lo]) * h;
    // What the distal neighbour (or the ground) does to the segment: a force at a point, and a moment
    // (sagittal about z, frontal about x, counter-clockwise in (x, y) and in (z, y)).
    double Fx = fx[i], Fy = fy[i], Fz = fz[i], Ax = ax[i], Ay = ay[i], Az = az[i], Ms = 0, Mf = 0;
#pragma GCC unroll 3
    for (std::size_t up = 0; up < 3; ++up) {
      const std::size_t k = 2 - up;  // foot, shank, thigh
      const LegSegment& q = seg[k];
      const double px = j[0][k][i], py = j[1][k][i], pz = j[2][k][i];
      const double cx = px + q.com * (j[0][k + 1][i] - px), cy = py + q.com * (j[1][k + 1][i] - py),
                   cz = pz + q.com * (j[2][k + 1][i] - pz);
      const double gx = acc[0][k] + q.com * (acc[0][k + 1] - acc[0][k]), gy = acc[1][k] + q.com * (acc[1][k + 1] - acc[1][k]),
                   gz = acc[2][k] + q.com * (acc[2][k + 1] - acc[2][k]);
      const double alpha_s = (omega[0][k][hi] - omega[0][k][lo]) * h, alpha_f = (omega[1][k][hi] - omega[1][k][lo]) * h;
      // m a = F_p + F_d + m g; I alpha = M_p + M_d + (r_p - c) x F_p + (r_d - c) x F_d.
      const double Px = q.mass * gx - Fx, Py = q.mass * (gy + g) - Fy, Pz = q.mass * gz - Fz;
      const double rx = px - cx, ry = py - cy, rz = pz - cz, dx = Ax - cx, dy = Ay - cy, dz = Az - cz;
      const double ms = q.inertia * alpha_s - Ms - (rx * Py - ry * Px) - (dx * Fy - dy * Fx);
      const double mf = q.inertia * alpha_f - Mf - (rz * Py - ry * Pz) - (dz * Fy - dy * Fz);
      result[0][k][i] = ms;
      result[1][k][i] = mf;
      // The segment above feels the opposite, at this segment's proximal joint.
      Fx = -Px, Fy = -Py, Fz = -Pz, Ms = -ms, Mf = -mf, Ax = px, Ay = py, Az = pz;
    }
  };
  if (n == 1) {  // standing still for an instant: the weights and the ground's force alone
    frame(0, 0, 0, 0.0);
    return;
  }
  frame(0, 0, 1, rate);
#pragma omp simd
  for (std::size_t i = 1; i < n - 1; ++i) frame(i, i - 1, i + 1, half);
  frame(n - 1, n - 2, n - 1, rate);
}

template <class Joint, class Force, class At>
BothPlanes leg_dynamics(std::size_t n, double rate, Joint&& joint, Force&& force_at, At&& point_at,
                        const std::array<LegSegment, 3>& seg, double g) {
  BothPlanes out;
  LegDynamics& S = out.sagittal;
  S.hip.resize(n), S.knee.resize(n), S.ankle.resize(n), S.thigh_omega.resize(n), S.shank_omega.resize(n), S.foot_omega.resize(n);
  out.frontal.hip.resize(n), out.frontal.knee.resize(n);
  if (n == 0) return out;
  const std::unique_ptr<double[]> store(new double[34 * n]);  // every element written before it is read
  double* columns = store.get();
  for (std::size_t q = 0; q < 4; ++q)
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 p = joint(q, i);
      columns[q * n + i] = p.x, columns[(4 + q) * n + i] = p.y, columns[(8 + q) * n + i] = p.z;
    }
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 f = force_at(i), a = point_at(i);
    for (std::size_t c = 0; c < 3; ++c) columns[(24 + c) * n + i] = f[static_cast<glm::length_t>(c)], columns[(27 + c) * n + i] = a[static_cast<glm::length_t>(c)];
  }
  solve_both_planes(n, rate, columns, seg, g, out);
  return out;
}

}  // namespace

LegDynamics leg_inverse_dynamics(const LegMotion& m, const std::array<LegSegment, 3>& seg, double g) {
  const std::vector<glm::dvec2>* joints[4] = {&m.hip, &m.knee, &m.ankle, &m.toe};
  auto joint = [&](std::size_t q, std::size_t i) { return glm::dvec3((*joints[q])[i], 0.0); };
  auto force = [&](std::size_t i) { return m.force.empty() ? glm::dvec3(0) : glm::dvec3(m.force[i], 0.0); };
  auto at = [&](std::size_t i) { return glm::dvec3(m.cop.empty() ? m.toe[i] : m.cop[i], 0.0); };
  return leg_dynamics(m.hip.size(), m.rate, joint, force, at, seg, g).sagittal;
}

namespace {

// Whether each frame of a trial falls in a stance of one side (from the detected events), and when that
// stance began and ended (s).
struct StanceFrames {
  std::vector<int> interval;  // index into `spans`, or -1 in swing
  std::vector<TimeInterval> spans;
};

StanceFrames stance_frames(const Trial& tr, Side side) {
  StanceFrames st;
  st.spans = stance_intervals(tr, side);
  // A foot that never strikes or lifts but stands on the floor (a subject standing still) is in stance
  // throughout.
  bool any = false;
  for (const GaitEventRecord& e : tr.events) any = any || e.side == side;
  if (!any && tr.frames() > 0) {
    const auto& S = tr.sites.front();
    const std::size_t h = index(side == Side::Right ? Site::RHeel : Site::LHeel), b = index(side == Side::Right ? Site::RBall : Site::LBall);
    if (std::min(S[h].y, S[b].y) < 0.01) st.spans = {{tr.time.front(), tr.time.back()}};
  }
  st.interval.assign(tr.frames(), -1);
  // The spans are in time order: one walk along the frames (where two touch, the later one wins).
  std::size_t k = 0;
  for (std::size_t f = 0; f < tr.frames() && k < st.spans.size(); ++f) {
    while (k + 1 < st.spans.size() && tr.time[f] >= st.spans[k + 1].begin - 1e-9) ++k;
    if (tr.time[f] >= st.spans[k].begin - 1e-9 && tr.time[f] <= st.spans[k].end + 1e-9) st.interval[f] = static_cast<int>(k);
  }
  return st;
}

// The trailing foot's share of the force across double support, from 1 at the leading foot's heel strike to
// 0 at the trailing foot's toe off: smooth at both ends.
double transition(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

}  // namespace

Kinetics compute_kinetics(const Trial& tr, const SegmentMass& mass, const KineticsOptions& options) {
  Kinetics k;
  const std::size_t n = tr.frames();
  for (auto& c : k.cop) c.assign(n, glm::dvec3(0));
  k.total_vertical.assign(n, 0.0), k.total_ap.assign(n, 0.0), k.total_ml.assign(n, 0.0);
  if (n < 3) {
    for (auto& v : k.frame) v.assign(n, 0.0);
    return k;
  }
  // The whole body's external force per kilogram: what its centre of mass needs, m (a + g).
  const double cutoff = options.cutoff_hz;
  const std::vector<glm::dvec3> a = derivative(derivative(low_pass(tr.com, tr.rate, cutoff), tr.rate), tr.rate);
  std::vector<glm::dvec3> total(n);
  for (std::size_t f = 0; f < n; ++f) total[f] = a[f] + glm::dvec3(0, kGravity, 0);

  const double per_weight = 1.0 / kGravity;  // N/kg to body weights (a product: a division per value is slow)
  const StanceFrames st[2] = {stance_frames(tr, Side::Right), stance_frames(tr, Side::Left)};
  std::vector<glm::dvec3> foot_force[2] = {std::vector<glm::dvec3>(n, glm::dvec3(0)), std::vector<glm::dvec3>(n, glm::dvec3(0))};
  // The trial's double supports seen whole (a heel strike, then the other foot's toe off), for the one under
  // way when the trial starts: it is taken to have begun that long before its toe off.
  const double start = tr.time.front(), stop = tr.time.back();
  double whole_sum = 0;
  int whole_n = 0;
  for (int lead = 0; lead < 2; ++lead)
    for (const TimeInterval& L : st[lead].spans) {
      if (L.begin <= start + 1e-9) continue;
      for (const TimeInterval& T : st[1 - lead].spans)
        if (T.begin < L.begin && T.end > L.begin && T.end < stop - 1e-9) whole_sum += T.end - L.begin, ++whole_n;
    }
  const double whole_ds = whole_n > 0 ? whole_sum / whole_n : 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    const int r = st[0].interval[f], l = st[1].interval[f];
    if (r < 0 && l < 0) continue;  // flight: no foot carries anything
    if (r < 0 || l < 0) {
      foot_force[r >= 0 ? 0 : 1][f] = total[f];
      continue;
    }
    // Double support: the foot whose stance began first trails; where both were down when the trial
    // started, the one that lifts first.
    const TimeInterval& R = st[0].spans[static_cast<std::size_t>(r)];
    const TimeInterval& L = st[1].spans[static_cast<std::size_t>(l)];
    const bool both_from_start = R.begin <= start + 1e-9 && L.begin <= start + 1e-9;
    const int trail = both_from_start ? (R.end <= L.end ? 0 : 1) : (R.begin <= L.begin ? 0 : 1);
    const TimeInterval& lead_span = trail == 0 ? L : R;
    const TimeInterval& trail_span = trail == 0 ? R : L;
    double t0 = lead_span.begin;
    if (t0 <= start + 1e-9) {
      // Under way when the trial starts: begun a whole double support before the trailing foot's toe off.
      // Standing on both feet, or with no whole double support to go by: halves.
      if (!(whole_ds > 0) || trail_span.end >= stop - 1e-9) {
        foot_force[0][f] = foot_force[1][f] = 0.5 * total[f];
        continue;
      }
      t0 = trail_span.end - whole_ds;
    }
    const double t1 = std::max(trail_span.end, t0 + 1e-6);
    // Ren et al. let the trailing foot's own force decay from its value at heel strike; here its share of the
    // whole body's force does (the same where the total is steady), so that neither foot pulls on the floor
    // where the total falls just after heel strike, when the body is caught.
    const glm::dvec3 trail_force = transition((tr.time[f] - t0) / (t1 - t0)) * total[f];
    foot_force[trail][f] = trail_force;
    foot_force[1 - trail][f] = total[f] - trail_force;
  }

  const Joint hip[2] = {Joint::RHip, Joint::LHip}, knee[2] = {Joint::RKnee, Joint::LKnee},
              ankle[2] = {Joint::RAnkle, Joint::LAnkle}, mid[2] = {Joint::RMidtarsal, Joint::LMidtarsal};
  const Site heel[2] = {Site::RHeel, Site::LHeel}, ball[2] = {Site::RBall, Site::LBall}, toe[2] = {Site::RToe, Site::LToe};
  // The pelvis's angular velocity in the sagittal plane (counter-clockwise +): an anterior tilt turns it
  // clockwise.
  std::vector<double> tilt(n);
  for (std::size_t f = 0; f < n; ++f) tilt[f] = -tr.angle[index(Angle::PelvisTilt)][f] * M_PI / 180.0;
  const std::vector<double> pelvis_omega = derivative(tilt, tr.rate);

  // Both legs' joints (hip, knee, ankle, midtarsal, right then left), filtered once, in three dimensions,
  // for both planes: the 24 channels run through the filter together.
  const std::unique_ptr<std::array<glm::dvec3, 8>[]> leg_joints_store(new std::array<glm::dvec3, 8>[n]);
  std::array<glm::dvec3, 8>* leg_joints = leg_joints_store.get();
  for (std::size_t f = 0; f < n; ++f)
    for (int s = 0; s < 2; ++s) {
      const Joint leg[4] = {hip[s], knee[s], ankle[s], mid[s]};
      for (int q = 0; q < 4; ++q) leg_joints[f][static_cast<std::size_t>(4 * s + q)] = tr.joints[f][index(leg[q])];
    }
  static_assert(sizeof(std::array<glm::dvec3, 8>) == 24 * sizeof(double));
  low_pass_interleaved(&leg_joints->front().x, n, 24, tr.rate, cutoff);

  for (int s = 0; s < 2; ++s) {
    const auto side = static_cast<std::size_t>(s);
    // The centre of pressure: along the foot's heel-to-toe line on the floor, from the heel at heel strike
    // to the ball by heel off (when the heel has risen 1 cm), then on to halfway from the ball to the toe tip
    // by toe off.
    std::vector<double> cop_along(n, 0.0);
    std::vector<glm::dvec3>& cop = k.cop[side];  // zero while the foot is off the ground
    std::vector<std::vector<std::size_t>> frames_of_span(st[s].spans.size());
    for (std::size_t f = 0; f < n; ++f)
      if (st[s].interval[f] >= 0) frames_of_span[static_cast<std::size_t>(st[s].interval[f])].push_back(f);
    for (std::size_t span_index = 0; span_index < st[s].spans.size(); ++span_index) {
      const std::vector<std::size_t>& frames = frames_of_span[span_index];
      if (frames.empty()) continue;
      double heel_low = 1e9;
      for (std::size_t f : frames) heel_low = std::min(heel_low, tr.sites[f][index(heel[s])].y);
      const TimeInterval span = st[s].spans[span_index];
      double heel_off = span.end;
      for (std::size_t f : frames)
        if (tr.sites[f][index(heel[s])].y > heel_low + 0.01) {
          heel_off = tr.time[f];
          break;
        }
      // The rates at which the two stretches are covered (1/s; products in the loop, not divisions).
      const double loading = 1.0 / std::max(heel_off - span.begin, 1e-6), rolling = 1.0 / std::max(span.end - heel_off, 1e-6);
      for (std::size_t f : frames) {
        const glm::dvec3 h = tr.sites[f][index(heel[s])], b = tr.sites[f][index(ball[s])], t = tr.sites[f][index(toe[s])];
        glm::dvec2 along(t.x - h.x, t.z - h.z);
        const double length = std::max(glm::length(along), 1e-6);
        along *= 1.0 / length;
        const double to_ball = glm::dot(glm::dvec2(b.x - h.x, b.z - h.z), along);
        const double end = to_ball + 0.5 * (length - to_ball);
        const double time = tr.time[f];
        double c;
        if (time <= heel_off) c = to_ball * std::clamp((time - span.begin) * loading, 0.0, 1.0);
        else c = to_ball + (end - to_ball) * std::clamp((time - heel_off) * rolling, 0.0, 1.0);
        cop_along[f] = c;
        cop[f] = glm::dvec3(h.x + c * along.x, 0.0, h.z + c * along.y);
      }
    }
    // This leg's filtered joints: hip, knee, ankle, midtarsal.
    auto joint_at = [&](std::size_t q, std::size_t f) { return leg_joints[f][4 * side + q]; };
    // The segments' lengths (for their moments of inertia): the mean over a frame in ten is plenty.
    double lengths[3] = {0, 0, 0};
    std::size_t sampled = 0;
    for (std::size_t f = 0; f < n; f += 10, ++sampled) {
      const auto& J = tr.joints[f];
      lengths[0] += glm::length(J[index(knee[s])] - J[index(hip[s])]);
      lengths[1] += glm::length(J[index(ankle[s])] - J[index(knee[s])]);
      lengths[2] += glm::length(J[index(mid[s])] - J[index(ankle[s])]);
    }
    for (double& l : lengths) l /= static_cast<double>(sampled);
    // The leg in the sagittal plane and, seen from behind, in the frontal one (across the walking direction,
    // +z the right, and up), per kilogram of body mass. The force on a stance foot acts at its centre of
    // pressure; the segments' radii of gyration about the fore-aft axis are taken as those about the
    // mediolateral one (long, slender segments).
    auto segment = [](double m, double com, double gyration, double length) {
      return LegSegment{m, m * (gyration * length) * (gyration * length), com};
    };
    const std::array<LegSegment, 3> segs = {segment(mass.thigh, mass.thigh_com, mass.thigh_gyration, lengths[0]),
                                            segment(mass.shank, mass.shank_com, mass.shank_gyration, lengths[1]),
                                            segment(mass.foot, mass.foot_com, mass.foot_gyration, lengths[2])};
    BothPlanes both = leg_dynamics(
        n, tr.rate, joint_at, [&](std::size_t f) { return foot_force[s][f]; }, [&](std::size_t f) { return cop[f]; }, segs, kGravity);
    LegDynamics& d = both.sagittal;
    LegDynamics& fd = both.frontal;
    // Counter-clockwise seen from behind turns the right leg's foot outwards: for the right leg that is the
    // abductors' moment on the distal segment, for the left one the adductors'.
    const double outwards = s == 0 ? 1.0 : -1.0;
    auto frame_of = [&](Kinetic q) -> std::vector<double>& { return k.frame[index(q) + side]; };
    for (Kinetic q : {Kinetic::GrfVerticalR, Kinetic::GrfApR, Kinetic::GrfMlR, Kinetic::CopXR}) frame_of(q).resize(n);
    double *vertical = frame_of(Kinetic::GrfVerticalR).data(), *ap = frame_of(Kinetic::GrfApR).data(),
           *ml = frame_of(Kinetic::GrfMlR).data(), *along = frame_of(Kinetic::CopXR).data();
    for (std::size_t f = 0; f < n; ++f) {
      vertical[f] = foot_force[s][f].y * per_weight;
      ap[f] = foot_force[s][f].x * per_weight;
      ml[f] = foot_force[s][f].z * per_weight;
      along[f] = st[s].interval[f] >= 0 ? cop_along[f] : 0.0;
      // Powers (moment x the joint's angular velocity), written over the segments' angular velocities, and
      // the internal moments, written over the solution's: plantarflexor, knee extensor and hip extensor
      // positive. Then the arrays become the curves' without a copy.
      const double ankle_power = d.ankle[f] * (d.foot_omega[f] - d.shank_omega[f]);
      const double knee_power = d.knee[f] * (d.shank_omega[f] - d.thigh_omega[f]);
      const double hip_power = d.hip[f] * (d.thigh_omega[f] - pelvis_omega[f]);
      d.foot_omega[f] = ankle_power, d.shank_omega[f] = knee_power, d.thigh_omega[f] = hip_power;
      d.ankle[f] = -d.ankle[f], d.hip[f] = -d.hip[f];
      fd.hip[f] *= outwards, fd.knee[f] *= outwards;
    }
    frame_of(Kinetic::AnkleMomentR) = std::move(d.ankle);
    frame_of(Kinetic::KneeMomentR) = std::move(d.knee);
    frame_of(Kinetic::HipMomentR) = std::move(d.hip);
    frame_of(Kinetic::AnklePowerR) = std::move(d.foot_omega);
    frame_of(Kinetic::KneePowerR) = std::move(d.shank_omega);
    frame_of(Kinetic::HipPowerR) = std::move(d.thigh_omega);
    frame_of(Kinetic::HipAbductorMomentR) = std::move(fd.hip);
    frame_of(Kinetic::KneeAbductorMomentR) = std::move(fd.knee);
  }
  for (std::size_t f = 0; f < n; ++f) {
    k.total_vertical[f] = total[f].y * per_weight;
    k.total_ap[f] = total[f].x * per_weight;
    k.total_ml[f] = total[f].z * per_weight;
  }
  const CycleSampler sampler[2] = {CycleSampler(tr, Side::Right), CycleSampler(tr, Side::Left)};
  for (std::size_t q = 0; q < kKineticCount; ++q) k.curve[q] = sampler[q % 2](k.frame[q]);
  return k;
}

glm::dvec3 world_force(const Kinetics& k, std::size_t side, std::size_t f) {
  const double ap = k.frame[index(Kinetic::GrfApR) + side][f], ml = k.frame[index(Kinetic::GrfMlR) + side][f];
  const double v = k.frame[index(Kinetic::GrfVerticalR) + side][f];
  if (f >= k.heading.size()) return {ap, v, ml};
  const double c = std::cos(k.heading[f]), s = std::sin(k.heading[f]);
  return {ap * c + ml * s, v, -ap * s + ml * c};
}

Kinetics compute_kinetics(const Trial& trial, const WalkPath& path, const SegmentMass& mass, const KineticsOptions& options) {
  if (path.points().empty()) return compute_kinetics(trial, mass, options);
  Trial straight = trial;
  auto straighten = [&](glm::dvec3& p) {
    const glm::dvec2 c = path.coordinates({p.x, p.z});
    p = {c.x, p.y, c.y};
  };
  for (auto& frame : straight.joints)
    for (glm::dvec3& p : frame) straighten(p);
  for (auto& frame : straight.sites)
    for (glm::dvec3& p : frame) straighten(p);
  for (glm::dvec3& p : straight.com) straighten(p);
  Kinetics k = compute_kinetics(straight, mass, options);
  k.heading.resize(trial.frames());
  for (std::size_t f = 0; f < trial.frames(); ++f) {
    k.heading[f] = path.heading(straight.joints[f][index(Joint::HumanoidRoot)].x);
    for (auto& cop : k.cop)
      if (f < cop.size() && cop[f] != glm::dvec3(0.0)) {
        const glm::dvec2 w = path.at(cop[f].x, cop[f].z);
        cop[f] = {w.x, cop[f].y, w.y};
      }
  }
  return k;
}

namespace {

// The largest value of a curve between two cycle percentages (inclusive), and where.
double peak(const std::array<double, 101>& c, double from_pct, double to_pct, double sign = 1.0, int* where = nullptr) {
  const int lo = std::clamp(static_cast<int>(std::floor(from_pct)), 0, 100), hi = std::clamp(static_cast<int>(std::ceil(to_pct)), 0, 100);
  double best = -1e300;
  for (int i = lo; i <= hi; ++i) {
    const double v = sign * c[static_cast<std::size_t>(i)];
    if (v > best) {
      best = v;
      if (where) *where = i;
    }
  }
  return std::max(best, 0.0);
}

}  // namespace

void kinetic_metrics(const Trial& tr, const Kinetics& k, GaitMetrics& m) {
  const double stance = m.stance_pct > 0 ? m.stance_pct : 60.0;
  // Each metric is the mean of the two sides' values from their mean curves.
  auto both = [&](Kinetic right, auto f) {
    return 0.5 * (f(k.curve[index(right)].mean) + f(k.curve[index(left_of(right))].mean));
  };
  // Vertical force: the first peak in the first half of stance, the second in the second half, the valley
  // the lowest between them.
  m.grf_vertical_peak1_bw = both(Kinetic::GrfVerticalR, [&](const auto& c) { return peak(c, 0, stance / 2); });
  m.grf_vertical_peak2_bw = both(Kinetic::GrfVerticalR, [&](const auto& c) { return peak(c, stance / 2, stance); });
  m.grf_vertical_valley_bw = both(Kinetic::GrfVerticalR, [&](const auto& c) {
    int p1 = 0, p2 = 0;
    peak(c, 0, stance / 2, 1.0, &p1);
    peak(c, stance / 2, stance, 1.0, &p2);
    return *std::min_element(c.begin() + p1, c.begin() + std::max(p1, p2) + 1);
  });
  m.grf_ap_braking_peak_bw = both(Kinetic::GrfApR, [&](const auto& c) { return peak(c, 0, stance, -1.0); });
  m.grf_ap_propulsive_peak_bw = both(Kinetic::GrfApR, [&](const auto& c) { return peak(c, 0, stance); });
  m.ankle_plantarflexor_moment_peak_nm_per_kg = both(Kinetic::AnkleMomentR, [&](const auto& c) { return peak(c, 0, stance); });
  m.knee_extensor_moment_peak_nm_per_kg = both(Kinetic::KneeMomentR, [&](const auto& c) { return peak(c, 0, 25); });
  m.hip_extensor_moment_peak_nm_per_kg = both(Kinetic::HipMomentR, [&](const auto& c) { return peak(c, 0, 35); });
  m.hip_flexor_moment_peak_nm_per_kg = both(Kinetic::HipMomentR, [&](const auto& c) { return peak(c, 30, 70, -1.0); });
  m.hip_abductor_moment_peak_nm_per_kg = both(Kinetic::HipAbductorMomentR, [&](const auto& c) { return peak(c, 0, stance); });
  m.knee_abductor_moment_peak_nm_per_kg = both(Kinetic::KneeAbductorMomentR, [&](const auto& c) { return peak(c, 0, stance); });
  m.ankle_power_a1_w_per_kg = both(Kinetic::AnklePowerR, [&](const auto& c) { return peak(c, 0, 45, -1.0); });
  m.ankle_power_a2_w_per_kg = both(Kinetic::AnklePowerR, [&](const auto& c) { return peak(c, 35, 70); });
  m.knee_power_k1_w_per_kg = both(Kinetic::KneePowerR, [&](const auto& c) { return peak(c, 0, 20, -1.0); });
  m.knee_power_k3_w_per_kg = both(Kinetic::KneePowerR, [&](const auto& c) { return peak(c, 45, 80, -1.0); });
  m.hip_power_h1_w_per_kg = both(Kinetic::HipPowerR, [&](const auto& c) { return peak(c, 0, 30); });
  m.hip_power_h3_w_per_kg = both(Kinetic::HipPowerR, [&](const auto& c) { return peak(c, 45, 80); });
  // Positive work over the stride: the positive part of the mean power curve, integrated over the mean
  // stride time.
  const double stride_time = m.stride_time_s;
  auto work = [&](const auto& c) {
    double w = 0;
    for (int i = 0; i < 100; ++i)
      w += 0.5 * (std::max(c[static_cast<std::size_t>(i)], 0.0) + std::max(c[static_cast<std::size_t>(i + 1)], 0.0));
    return w * stride_time / 100.0;
  };
  m.positive_work_hip_j_per_kg = both(Kinetic::HipPowerR, work);
  m.positive_work_knee_j_per_kg = both(Kinetic::KneePowerR, work);
  m.positive_work_ankle_j_per_kg = both(Kinetic::AnklePowerR, work);
  const double all = m.positive_work_hip_j_per_kg + m.positive_work_knee_j_per_kg + m.positive_work_ankle_j_per_kg;
  m.hip_work_share_pct = all > 0 ? 100.0 * m.positive_work_hip_j_per_kg / all : 0.0;
  // The mean vertical force of both feet over whole right strides (first to last right heel strike): one
  // body weight on level ground.
  int first = -1, last = -1;
  for (const GaitEventRecord& e : tr.events)
    if (e.side == Side::Right && e.heel_strike) {
      if (first < 0) first = e.frame;
      last = e.frame;
    }
  double sum = 0;
  for (int f = first; first >= 0 && f < last; ++f) sum += k.total_vertical[static_cast<std::size_t>(f)];
  m.grf_vertical_mean_bw = last > first && first >= 0 ? sum / (last - first) : 0.0;
}

}  // namespace agewalk
