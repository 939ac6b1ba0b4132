#include "viz/body_figure.h"

#include "viz/skeleton_figure.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {

enum Girth { kThighTop, kThighMid, kKnee, kCalf, kAnkle, kShoulder, kElbow, kWrist, kNeck, kWaist };

// The limbs: polylines, each point `along` the way between two joints (or sites; -1: between the
// shoulders), with the girth there.
struct Limb {
  int side;  // 0 right, 1 left, -1 trunk
  bool leg;
  std::array<int, 3> from, to;  // joint/site indices of the polyline's points' ends (-100: unused)
  std::array<double, 3> along;
  std::array<Girth, 3> girth;
  int points;
};

constexpr int kUnused = -100;
int J(Joint j) { return static_cast<int>(index(j)); }

const std::array<Limb, 9> kLimbs = {{
    {0, true, {J(Joint::RHip), J(Joint::RHip), J(Joint::RKnee)}, {J(Joint::RKnee), J(Joint::RKnee), J(Joint::RKnee)},
     {0.0, 0.45, 0.0}, {kThighTop, kThighMid, kKnee}, 3},
    {1, true, {J(Joint::LHip), J(Joint::LHip), J(Joint::LKnee)}, {J(Joint::LKnee), J(Joint::LKnee), J(Joint::LKnee)},
     {0.0, 0.45, 0.0}, {kThighTop, kThighMid, kKnee}, 3},
    {0, true, {J(Joint::RKnee), J(Joint::RKnee), J(Joint::RAnkle)}, {J(Joint::RAnkle), J(Joint::RAnkle), J(Joint::RAnkle)},
     {0.0, 0.3, 0.0}, {kKnee, kCalf, kAnkle}, 3},
    {1, true, {J(Joint::LKnee), J(Joint::LKnee), J(Joint::LAnkle)}, {J(Joint::LAnkle), J(Joint::LAnkle), J(Joint::LAnkle)},
     {0.0, 0.3, 0.0}, {kKnee, kCalf, kAnkle}, 3},
    {0, false, {J(Joint::RShoulder), J(Joint::RElbow), kUnused}, {J(Joint::RShoulder), J(Joint::RElbow), kUnused},
     {0.0, 0.0, 0.0}, {kShoulder, kElbow, kElbow}, 2},
    {1, false, {J(Joint::LShoulder), J(Joint::LElbow), kUnused}, {J(Joint::LShoulder), J(Joint::LElbow), kUnused},
     {0.0, 0.0, 0.0}, {kShoulder, kElbow, kElbow}, 2},
    {0, false, {J(Joint::RElbow), J(Joint::RWrist), kUnused}, {J(Joint::RElbow), J(Joint::RWrist), kUnused},
     {0.0, 0.0, 0.0}, {kElbow, kWrist, kWrist}, 2},
    {1, false, {J(Joint::LElbow), J(Joint::LWrist), kUnused}, {J(Joint::LElbow), J(Joint::LWrist), kUnused},
     {0.0, 0.0, 0.0}, {kElbow, kWrist, kWrist}, 2},
    // The neck, from between the shoulders to the skull base.
    {-1, false, {-1, J(Joint::Skullbase), kUnused}, {-1, J(Joint::Skullbase), kUnused}, {0.0, 0.0, 0.0},
     {kNeck, kNeck, kNeck}, 2},
}};
constexpr int kLimbPoints = 3 * 4 + 2 * 5;

// The joints rounded by a ball as wide as the limb there.
const std::array<std::pair<int, Girth>, 10> kBalls = {{{J(Joint::RKnee), kKnee}, {J(Joint::LKnee), kKnee},
                                                       {J(Joint::RAnkle), kAnkle}, {J(Joint::LAnkle), kAnkle},
                                                       {J(Joint::RShoulder), kShoulder}, {J(Joint::LShoulder), kShoulder},
                                                       {J(Joint::RElbow), kElbow}, {J(Joint::LElbow), kElbow},
                                                       {J(Joint::RWrist), kWrist}, {J(Joint::LWrist), kWrist}}};

double unit(double x) { return std::clamp(x, 0.0, 1.0); }

constexpr int kTubeSides = 18;

// Places an actor whose model spans the unit axes: columns ex, ey, ez (scaled axes) and origin o.
void place_actor(vtkActor* a, const glm::dvec3& o, const glm::dvec3& ex, const glm::dvec3& ey, const glm::dvec3& ez) {
  vtkMatrix4x4* m = a->GetUserMatrix();
  for (int r = 0; r < 3; ++r) {
    m->SetElement(r, 0, ex[r]);
    m->SetElement(r, 1, ey[r]);
    m->SetElement(r, 2, ez[r]);
    m->SetElement(r, 3, o[r]);
  }
  m->Modified();
  a->Modified();
}

// Unit vectors: `up` as given, `right` made perpendicular to it, forward completing the frame.
void frame(const glm::dvec3& up_in, const glm::dvec3& right_in, glm::dvec3& fwd, glm::dvec3& up, glm::dvec3& right) {
  up = glm::normalize(up_in);
  right = right_in - glm::dot(right_in, up) * up;
  right = glm::length(right) > 1e-9 ? glm::normalize(right) : glm::dvec3(0, 0, 1);
  fwd = glm::cross(up, right);
}

}  // namespace

// The whole body is one mesh whose points are posed here, frame by frame: one drawing call per body, where
// a pipeline per part (a tube filter, a glyph filter, an actor for each ellipsoid and shoe) cost the
// software renderer as much as the rest of the frame.
BodyFigure::BodyFigure(vtkRenderer* ren, const SubjectResult& s, std::size_t subject, const Style& style, double opacity,
                       double lane_z)
    : lane_z_(lane_z) {
  const Colour own = style.subjects[subject % style.subjects.size()];
  // Clothes: a light shade of the subject's colour on the upper body, a darker one on the legs; skin on the
  // head and hands; shoes in the side colours.
  // (Not so light that an orange top reads as skin.)
  auto rgb = [](double r, double g, double b) {
    return std::array<unsigned char, 3>{static_cast<unsigned char>(std::lround(255 * r)), static_cast<unsigned char>(std::lround(255 * g)),
                                        static_cast<unsigned char>(std::lround(255 * b))};
  };
  const auto top = rgb(0.78 * own.r / 255.0 + 0.22, 0.78 * own.g / 255.0 + 0.22, 0.78 * own.b / 255.0 + 0.22);
  const auto legs = rgb(0.62 * own.r / 255.0, 0.62 * own.g / 255.0, 0.62 * own.b / 255.0);
  const auto skin = rgb(0.87, 0.72, 0.60);
  const auto right = rgb(style.right.r / 255.0, style.right.g / 255.0, style.right.b / 255.0);
  const auto left = rgb(style.left.r / 255.0, style.left.g / 255.0, style.left.b / 255.0);

  // The limbs as tubes; the joints rounded by a ball as wide as the limb there (the arms' in the top's
  // colour); then chest, belly, pelvis, head, hands and shoes (rear foot, toes).
  for (const Limb& l : kLimbs) tubes_.push_back(mesh_.add_tube(l.points, kTubeSides, l.leg ? legs : top));
  for (const auto& b : kBalls) balls_.push_back(mesh_.add_sphere(16, 10, b.second == kKnee || b.second == kAnkle ? legs : top));
  chest_ = mesh_.add_sphere(24, 16, top);
  mesh_.add_sphere(24, 16, top);   // belly
  mesh_.add_sphere(24, 16, legs);  // pelvis
  mesh_.add_sphere(24, 16, skin);  // head
  for (int k = 0; k < 2; ++k) mesh_.add_sphere(12, 8, skin);
  for (int k = 0; k < 2; ++k) mesh_.add_box(k == 0 ? right : left), mesh_.add_box(k == 0 ? right : left);
  // Some ambient light, so that faces turned from the light (a shoe's top seen from the side) are never black.
  mesh_.finish(ren, opacity, 0.3, 0.75, 0.12, 20);

  // A soft shadow on the floor under the body: a disc darkest in the middle, fading to the floor at its rim
  // (colours blended into the floor's, so the shadow is opaque unless the body is translucent). Under the
  // metre lines and the footprints.
  {
    constexpr int kSides = 40;
    constexpr std::array<double, 4> kRadius = {0.0, 0.45, 0.75, 1.0}, kDarkness = {0.30, 0.28, 0.14, 0.0};
    const double shade_rgb[3] = {0.15, 0.15, 0.17};
    const bool translucent = opacity < 1.0;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetNumberOfComponents(translucent ? 4 : 3);
    for (std::size_t r = 0; r < kRadius.size(); ++r)
      for (int k = 0; k < (r == 0 ? 1 : kSides); ++k) {
        const double a = 2.0 * M_PI * k / kSides;
        pts->InsertNextPoint(kRadius[r] * std::cos(a), 0, kRadius[r] * std::sin(a));
        const double d = kDarkness[r];
        unsigned char c[4];
        for (int i = 0; i < 3; ++i)
          c[i] = static_cast<unsigned char>(std::lround(255 * (translucent ? shade_rgb[i] : kGroundRgb[i] + d * (shade_rgb[i] - kGroundRgb[i]))));
        c[3] = static_cast<unsigned char>(std::lround(255 * d * opacity));
        rgba->InsertNextTypedTuple(c);
      }
    vtkNew<vtkCellArray> disc_tris;
    auto ring = [](std::size_t r, int k) { return r == 0 ? vtkIdType{0} : static_cast<vtkIdType>(1 + (r - 1) * kSides + (k % kSides)); };
    for (int k = 0; k < kSides; ++k) {
      const vtkIdType fan[3] = {0, ring(1, k + 1), ring(1, k)};
      disc_tris->InsertNextCell(3, fan);
      for (std::size_t r = 1; r + 1 < kRadius.size(); ++r) {
        const vtkIdType q[4] = {ring(r, k), ring(r, k + 1), ring(r + 1, k + 1), ring(r + 1, k)};
        disc_tris->InsertNextCell(4, q);
      }
    }
    vtkNew<vtkPolyData> disc;
    disc->SetPoints(pts);
    disc->SetPolys(disc_tris);
    disc->GetPointData()->SetScalars(rgba);
    vtkNew<vtkPolyDataMapper> dm;
    dm->SetInputData(disc);
    dm->SetColorModeToDirectScalars();
    shadow_ = vtkSmartPointer<vtkActor>::New();
    shadow_->SetMapper(dm);
    shadow_->GetProperty()->SetLighting(false);
    vtkNew<vtkMatrix4x4> sm;
    shadow_->SetUserMatrix(sm);
  }
  ren->AddActor(shadow_);
  resize(s);
}

void BodyFigure::resize(const SubjectResult& s) {
  const BodyDimensions& d = s.subject.body.dims();
  const double h = d.height / 1.75;
  // Girths as fractions of height, for a lean adult; women's thighs and hips a little fuller, shoulders and
  // arms a little slighter than men's (design decision: the project ships no girth tables).
  const bool female = s.subject.subject.sex == Sex::Female;
  const double legs = female ? 1.05 : 1.0, arms = female ? 0.92 : 1.0, hips = female ? 1.07 : 1.0;
  Sizes z;
  z.thigh_top = 0.085 * h * legs;
  z.knee = 0.052 * h * legs;
  z.calf = 0.058 * h * legs;
  z.ankle = 0.034 * h;
  z.shoulder = 0.050 * h * arms;
  z.elbow = 0.037 * h * arms;
  z.wrist = 0.027 * h * arms;
  z.neck = 0.055 * h * arms;
  z.waist = 0.125 * h * hips;
  z.chest_depth = (female ? 0.115 : 0.12) * h;
  z.chest_width = 0.5 * d.shoulder_width * 0.86;
  z.pelvis_width = 0.5 * d.pelvis_width * hips + 0.07 * h;
  z.pelvis_depth = 0.11 * h * hips;
  z.pelvis_height = 0.11 * h;
  z.hand_width = 0.042 * h;
  z.hand_thickness = 0.016 * h;
  z.foot_width = d.foot_width;
  z.shoe_height = 0.85 * d.ankle_height;
  z.toe_height = 0.45 * d.ankle_height;
  z.heel_margin = 0.28 * d.ankle_height;
  z.shadow_length = 0.42 * h;
  z.shadow_width = 0.24 * h;
  size_ = z;
  const double girth[] = {z.thigh_top, 0.5 * (z.thigh_top + z.knee) * 1.05, z.knee, z.calf, z.ankle,
                          z.shoulder, z.elbow, z.wrist, z.neck, z.waist};
  radii_.clear();
  for (const Limb& l : kLimbs)
    for (int k = 0; k < l.points; ++k) radii_.push_back(girth[l.girth[static_cast<std::size_t>(k)]]);
  for (const auto& b : kBalls) radii_.push_back(girth[b.second]);
}

void BodyFigure::pose(const Trial& tr, double f, double dx) {
  const glm::dvec3 shift(dx, 0, lane_z_);
  auto P = [&](int k) { return trial_point(tr, f, k) + shift; };
  const glm::dvec3 root = P(J(Joint::HumanoidRoot)), rs = P(J(Joint::RShoulder)), ls = P(J(Joint::LShoulder));
  const glm::dvec3 mid_shoulder = 0.5 * (rs + ls);
  // Point -1 of a limb: between the shoulders.
  auto at = [&](int k) { return k == -1 ? mid_shoulder : P(k); };
  std::size_t r = 0;
  for (std::size_t limb = 0; limb < kLimbs.size(); ++limb) {
    const Limb& l = kLimbs[limb];
    std::array<glm::dvec3, 3> line{};
    for (int k = 0; k < l.points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const glm::dvec3 a = at(l.from[i]), b = at(l.to[i]);
      line[i] = a + unit(l.along[i]) * (b - a);
    }
    mesh_.place_tube(tubes_[limb], line.data(), &radii_[r]);
    r += static_cast<std::size_t>(l.points);
  }
  for (std::size_t k = 0; k < kBalls.size(); ++k) mesh_.place_ball(balls_[k], P(kBalls[k].first), radii_[r + k]);
  const std::size_t chest = chest_, belly = chest + 1, pelvis = chest + 2, head = chest + 3, hands = chest + 4, shoes = chest + 6;

  const Sizes& z = size_;
  glm::dvec3 fwd, up, right;
  // The chest: an ellipsoid over the upper trunk, turned with the shoulders.
  frame(mid_shoulder - root, rs - ls, fwd, up, right);
  const double trunk = glm::length(mid_shoulder - root);
  mesh_.place(chest, root + 0.64 * (mid_shoulder - root), fwd * z.chest_depth, up * (0.40 * trunk), right * z.chest_width);
  // The abdomen joins it to the pelvis.
  mesh_.place(belly, root + 0.28 * (mid_shoulder - root), fwd * (0.92 * z.chest_depth), up * (0.26 * trunk),
        right * (0.86 * z.chest_width));
  // The pelvis, turned with the hips.
  const glm::dvec3 rh = P(J(Joint::RHip)), lh = P(J(Joint::LHip));
  frame(mid_shoulder - root, rh - lh, fwd, up, right);
  mesh_.place(pelvis, 0.5 * (rh + lh) + up * (0.25 * z.pelvis_height), fwd * z.pelvis_depth, up * z.pelvis_height,
        right * z.pelvis_width);
  // The head: between the skull base and the top of the head, a little deeper than wide.
  const glm::dvec3 base = P(J(Joint::Skullbase)), crown = P(site_point(Site::HeadTop));
  frame(crown - base, rs - ls, fwd, up, right);
  const double head_size = glm::length(crown - base);
  mesh_.place(head, base + 0.5 * (crown - base) + fwd * (0.08 * head_size), fwd * (0.5 * head_size * 0.86), up * (0.5 * head_size * 1.02),
        right * (0.5 * head_size * 0.74));
  for (int k = 0; k < 2; ++k) {
    // Hands: flattened ellipsoids from the wrist to the finger tips.
    const glm::dvec3 wrist = P(J(k == 0 ? Joint::RWrist : Joint::LWrist)), tip = P(site_point(k == 0 ? Site::RHand : Site::LHand));
    frame(tip - wrist, rs - ls, fwd, up, right);
    const double len = glm::length(tip - wrist);
    mesh_.place(hands + static_cast<std::size_t>(k), wrist + 0.5 * (tip - wrist), fwd * z.hand_thickness, up * (0.5 * len),
          right * (0.5 * z.hand_width));
    // Shoes: the rear foot, from behind the heel to the ball, with its sole on the foot's sole plane (found
    // from the ankle, the midtarsal joint and the heel point, which lie in the foot's own sagittal plane);
    // the toes, from the ball to the tip, bent with them.
    const glm::dvec3 ankle = P(J(k == 0 ? Joint::RAnkle : Joint::LAnkle)), midtarsal = P(J(k == 0 ? Joint::RMidtarsal : Joint::LMidtarsal));
    const glm::dvec3 heel = P(site_point(k == 0 ? Site::RHeel : Site::LHeel)), ballp = P(site_point(k == 0 ? Site::RBall : Site::LBall));
    const glm::dvec3 toe = P(site_point(k == 0 ? Site::RToe : Site::LToe));
    glm::dvec3 across = glm::cross(heel - ankle, midtarsal - ankle);
    across = glm::length(across) > 1e-12 ? glm::normalize(across) : glm::dvec3(0, 0, 1);
    const glm::dvec3 sole_fwd = glm::normalize(ballp - heel - glm::dot(ballp - heel, across) * across);
    const glm::dvec3 sole_up = glm::cross(across, sole_fwd);
    // The sole passes through the ball; the heel point is a little above it (the heel's rounded back).
    const double back = glm::dot(heel - ballp, sole_fwd) - z.heel_margin;
    const glm::dvec3 origin = ballp + back * sole_fwd;
    mesh_.place(shoes + 2 * static_cast<std::size_t>(k), origin, sole_fwd * (-back), sole_up * z.shoe_height, across * z.foot_width);
    const glm::dvec3 toe_fwd = glm::normalize(toe - ballp);
    const glm::dvec3 toe_up = glm::normalize(glm::cross(across, toe_fwd));
    mesh_.place(shoes + 2 * static_cast<std::size_t>(k) + 1, ballp, toe_fwd * glm::length(toe - ballp), toe_up * z.toe_height,
          across * (0.92 * z.foot_width));
  }
  // The shadow under the pelvis, on the floor.
  mesh_.done();
  place_actor(shadow_, glm::dvec3(root.x, 0.0005, root.z), glm::dvec3(z.shadow_length, 0, 0), glm::dvec3(0, 1, 0),
              glm::dvec3(0, 0, z.shadow_width));
}

}  // namespace agewalk
