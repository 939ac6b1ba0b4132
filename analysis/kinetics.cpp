#include "analysis/kinetics.h"

#include <algorithm>
#include <type_traits>
#include <cmath>

namespace agewalk {

namespace {

double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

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
void low_pass_interleaved(double* data, std::size_t frames, std::size_t channels, double rate, double cutoff_hz) {
  const std::size_t n = frames, c = channels;
  if (cutoff_hz <= 0 || n < 4 || cutoff_hz >= 0.5 * rate || c == 0) return;
  const Butterworth b(rate, cutoff_hz);
  const double a0 = b.a0, a1 = b.a1, a2 = b.a2, b1 = b.b1, b2 = b.b2;
  // Padded with a reflection of the first samples, so that the start does not ring.
  const std::size_t pad = b.pad(n);
  std::vector<double> in((n + pad) * c), out((n + pad) * c);
  auto pass = [&](bool backwards) {
    // Frame i of the series in the direction of the pass.
    auto at = [&](std::size_t i) { return data + (backwards ? n - 1 - i : i) * c; };
    for (std::size_t i = 0; i < pad; ++i) {
      const double* first = at(0);
      const double* mirror = at(pad - i);
      for (std::size_t k = 0; k < c; ++k) in[i * c + k] = 2.0 * first[k] - mirror[k];
    }
    for (std::size_t i = 0; i < n; ++i) std::copy(at(i), at(i) + c, in.begin() + static_cast<std::ptrdiff_t>((pad + i) * c));
    std::copy(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(2 * c), out.begin());
    for (std::size_t i = 2; i < n + pad; ++i) {
      const double* x0 = &in[i * c];
      const double* x1 = x0 - c;
      const double* x2 = x1 - c;
      double* y0 = &out[i * c];
      const double* y1 = y0 - c;
      const double* y2 = y1 - c;
      for (std::size_t k = 0; k < c; ++k) y0[k] = a0 * x0[k] + a1 * x1[k] + a2 * x2[k] + b1 * y1[k] + b2 * y2[k];
    }
    for (std::size_t i = 0; i < n; ++i) std::copy(&out[(pad + i) * c], &out[(pad + i) * c] + c, at(i));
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

LegDynamics leg_inverse_dynamics(const LegMotion& m, const std::array<LegSegment, 3>& seg, double g) {
  const std::size_t n = m.hip.size();
  LegDynamics out;
  out.hip.assign(n, 0.0), out.knee.assign(n, 0.0), out.ankle.assign(n, 0.0);
  // Segments from proximal to distal end: thigh hip->knee, shank knee->ankle, foot ankle->toe.
  const std::vector<glm::dvec2>* ends[3][2] = {{&m.hip, &m.knee}, {&m.knee, &m.ankle}, {&m.ankle, &m.toe}};
  std::array<std::vector<double>, 3> alpha;
  std::array<std::vector<glm::dvec2>, 3> com, acc;
  std::array<std::vector<double>, 3> omega;
  for (int s = 0; s < 3; ++s) {
    const auto& p = *ends[s][0];
    const auto& d = *ends[s][1];
    com[s].resize(n);
    for (std::size_t i = 0; i < n; ++i) com[s][i] = p[i] + seg[s].com * (d[i] - p[i]);
    acc[s] = derivative(derivative(com[s], m.rate), m.rate);
    // The segment's angular velocity from its direction and that direction's rate of change (the angle's
    // derivative, without the angle: no arc tangent per frame and nothing to unwrap).
    std::vector<glm::dvec2> dir(n);
    for (std::size_t i = 0; i < n; ++i) dir[i] = d[i] - p[i];
    const std::vector<glm::dvec2> turn = derivative(dir, m.rate);
    omega[s].resize(n);
    for (std::size_t i = 0; i < n; ++i) omega[s][i] = cross(dir[i], turn[i]) / std::max(glm::dot(dir[i], dir[i]), 1e-12);
    alpha[s] = derivative(omega[s], m.rate);
  }
  out.thigh_omega = omega[0], out.shank_omega = omega[1], out.foot_omega = omega[2];
  const glm::dvec2 gravity(0, -g);
  for (std::size_t i = 0; i < n; ++i) {
    // What the distal neighbour (or the ground) does to the segment: a force at a point, and a moment.
    glm::dvec2 force = m.force.empty() ? glm::dvec2(0) : m.force[i];
    glm::dvec2 at = m.cop.empty() ? m.toe[i] : m.cop[i];
    double moment = 0;
    double* result[3] = {&out.hip[i], &out.knee[i], &out.ankle[i]};
    for (int s = 2; s >= 0; --s) {
      const LegSegment& q = seg[static_cast<std::size_t>(s)];
      const glm::dvec2 c = com[s][i], joint = (*ends[s][0])[i];
      // m a = F_p + F_d + m g; I alpha = M_p + M_d + (r_p - c) x F_p + (r_d - c) x F_d.
      const glm::dvec2 f_p = q.mass * (acc[s][i] - gravity) - force;
      const double m_p = q.inertia * alpha[s][i] - moment - cross(joint - c, f_p) - cross(at - c, force);
      *result[s] = m_p;
      // The segment above feels the opposite, at this segment's proximal joint.
      force = -f_p;
      moment = -m_p;
      at = joint;
    }
  }
  return out;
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
  for (auto& v : k.frame) v.assign(n, 0.0);
  for (auto& c : k.cop) c.assign(n, glm::dvec3(0));
  k.total_vertical.assign(n, 0.0), k.total_ap.assign(n, 0.0), k.total_ml.assign(n, 0.0);
  if (n < 3) return k;
  // The whole body's external force per kilogram: what its centre of mass needs, m (a + g).
  const double cutoff = options.cutoff_hz;
  const std::vector<glm::dvec3> a = derivative(derivative(low_pass(tr.com, tr.rate, cutoff), tr.rate), tr.rate);
  std::vector<glm::dvec3> total(n);
  for (std::size_t f = 0; f < n; ++f) total[f] = a[f] + glm::dvec3(0, kGravity, 0);

  const StanceFrames st[2] = {stance_frames(tr, Side::Right), stance_frames(tr, Side::Left)};
  std::vector<glm::dvec3> foot_force[2] = {std::vector<glm::dvec3>(n, glm::dvec3(0)), std::vector<glm::dvec3>(n, glm::dvec3(0))};
  for (std::size_t f = 0; f < n; ++f) {
    const int r = st[0].interval[f], l = st[1].interval[f];
    if (r < 0 && l < 0) continue;  // flight: no foot carries anything
    if (r < 0 || l < 0) {
      foot_force[r >= 0 ? 0 : 1][f] = total[f];
      continue;
    }
    // Double support: the foot whose stance began first trails.
    const TimeInterval& R = st[0].spans[static_cast<std::size_t>(r)];
    const TimeInterval& L = st[1].spans[static_cast<std::size_t>(l)];
    const int trail = R.begin <= L.begin ? 0 : 1;
    const TimeInterval& lead_span = trail == 0 ? L : R;
    const TimeInterval& trail_span = trail == 0 ? R : L;
    // A double support already under way when the trial starts, or standing on both feet: halves.
    if (lead_span.begin <= tr.time.front() + 1e-9) {
      foot_force[0][f] = foot_force[1][f] = 0.5 * total[f];
      continue;
    }
    const double t0 = lead_span.begin, t1 = std::max(trail_span.end, t0 + 1e-6);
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
  std::vector<std::array<glm::dvec3, 8>> leg_joints(n);
  for (std::size_t f = 0; f < n; ++f)
    for (int s = 0; s < 2; ++s) {
      const Joint leg[4] = {hip[s], knee[s], ankle[s], mid[s]};
      for (int q = 0; q < 4; ++q) leg_joints[f][static_cast<std::size_t>(4 * s + q)] = tr.joints[f][index(leg[q])];
    }
  static_assert(sizeof(std::array<glm::dvec3, 8>) == 24 * sizeof(double));
  low_pass_interleaved(&leg_joints.data()->front().x, n, 24, tr.rate, cutoff);

  for (int s = 0; s < 2; ++s) {
    const auto side = static_cast<std::size_t>(s);
    // The centre of pressure: along the foot's heel-to-toe line on the floor, from the heel at heel strike
    // to the ball by heel off (when the heel has risen 1 cm), then on to halfway from the ball to the toe tip
    // by toe off.
    std::vector<double> cop_along(n, 0.0);
    std::vector<glm::dvec3> cop(n, glm::dvec3(0));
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
      for (std::size_t f : frames) {
        const glm::dvec3 h = tr.sites[f][index(heel[s])], b = tr.sites[f][index(ball[s])], t = tr.sites[f][index(toe[s])];
        glm::dvec2 along(t.x - h.x, t.z - h.z);
        const double length = std::max(glm::length(along), 1e-6);
        along /= length;
        const double to_ball = glm::dot(glm::dvec2(b.x - h.x, b.z - h.z), along);
        const double end = to_ball + 0.5 * (length - to_ball);
        const double time = tr.time[f];
        double c;
        if (time <= heel_off) c = to_ball * std::clamp((time - span.begin) / std::max(heel_off - span.begin, 1e-6), 0.0, 1.0);
        else c = to_ball + (end - to_ball) * std::clamp((time - heel_off) / std::max(span.end - heel_off, 1e-6), 0.0, 1.0);
        cop_along[f] = c;
        cop[f] = glm::dvec3(h.x + c * along.x, 0.0, h.z + c * along.y);
      }
    }
    k.cop[side] = cop;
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
    // The leg in the sagittal plane, per kilogram of body mass.
    LegMotion lm;
    lm.rate = tr.rate;
    auto project = [&](LegMotion& m, auto plane, auto force_of) {
      for (auto* v : {&m.hip, &m.knee, &m.ankle, &m.toe, &m.force, &m.cop}) v->resize(n);
      for (std::size_t f = 0; f < n; ++f) {
        m.hip[f] = plane(joint_at(0, f));
        m.knee[f] = plane(joint_at(1, f));
        m.ankle[f] = plane(joint_at(2, f));
        m.toe[f] = plane(joint_at(3, f));
        m.force[f] = force_of(foot_force[s][f]);
        m.cop[f] = plane(cop[f]);
      }
    };
    project(lm, [](const glm::dvec3& p) { return glm::dvec2(p.x, p.y); }, [](const glm::dvec3& F) { return glm::dvec2(F.x, F.y); });
    auto segment = [](double m, double com, double gyration, double length) {
      return LegSegment{m, m * (gyration * length) * (gyration * length), com};
    };
    const std::array<LegSegment, 3> segs = {segment(mass.thigh, mass.thigh_com, mass.thigh_gyration, lengths[0]),
                                            segment(mass.shank, mass.shank_com, mass.shank_gyration, lengths[1]),
                                            segment(mass.foot, mass.foot_com, mass.foot_gyration, lengths[2])};
    const LegDynamics d = leg_inverse_dynamics(lm, segs);
    // The same leg in the frontal plane, seen from behind: across the walking direction (+z, the right) and
    // up. The force on a stance foot acts at its centre of pressure; the segments' radii of gyration about
    // the fore-aft axis are taken as those about the mediolateral one (long, slender segments).
    LegMotion frontal;
    frontal.rate = tr.rate;
    project(frontal, [](const glm::dvec3& p) { return glm::dvec2(p.z, p.y); }, [](const glm::dvec3& F) { return glm::dvec2(F.z, F.y); });
    const LegDynamics fd = leg_inverse_dynamics(frontal, segs);
    // Counter-clockwise seen from behind turns the right leg's foot outwards: for the right leg that is the
    // abductors' moment on the distal segment, for the left one the adductors'.
    const double outwards = s == 0 ? 1.0 : -1.0;
    for (std::size_t f = 0; f < n; ++f) {
      auto put = [&](Kinetic q, double v) { k.frame[index(q) + side][f] = v; };
      put(Kinetic::GrfVerticalR, foot_force[s][f].y / kGravity);
      put(Kinetic::GrfApR, foot_force[s][f].x / kGravity);
      put(Kinetic::GrfMlR, foot_force[s][f].z / kGravity);
      put(Kinetic::CopXR, st[s].interval[f] >= 0 ? cop_along[f] : 0.0);
      // Internal moments: plantarflexor, knee extensor and hip extensor positive.
      put(Kinetic::AnkleMomentR, -d.ankle[f]);
      put(Kinetic::KneeMomentR, d.knee[f]);
      put(Kinetic::HipMomentR, -d.hip[f]);
      put(Kinetic::AnklePowerR, d.ankle[f] * (d.foot_omega[f] - d.shank_omega[f]));
      put(Kinetic::KneePowerR, d.knee[f] * (d.shank_omega[f] - d.thigh_omega[f]));
      put(Kinetic::HipPowerR, d.hip[f] * (d.thigh_omega[f] - pelvis_omega[f]));
      put(Kinetic::HipAbductorMomentR, outwards * fd.hip[f]);
      put(Kinetic::KneeAbductorMomentR, outwards * fd.knee[f]);
    }
  }
  for (std::size_t f = 0; f < n; ++f) {
    k.total_vertical[f] = total[f].y / kGravity;
    k.total_ap[f] = total[f].x / kGravity;
    k.total_ml[f] = total[f].z / kGravity;
  }
  const CycleSampler sampler[2] = {CycleSampler(tr, Side::Right), CycleSampler(tr, Side::Left)};
  for (std::size_t q = 0; q < kKineticCount; ++q) k.curve[q] = sampler[q % 2](k.frame[q]);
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
