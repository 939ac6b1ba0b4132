#include "viz/crowd.h"

#include "engine/atomic_file.h"
#include "engine/cpu_state.h"
#include "viz/body_figure.h"
#include "viz/png.h"
#include "viz/x_display.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {

constexpr std::size_t kPointsPerWalker = kJointCount + kSiteCount;

// The skeleton's lines, as point indices of a walker (joints, then sites).
constexpr std::size_t J(Joint j) { return index(j); }
constexpr std::size_t S(Site s) { return kJointCount + index(s); }
const std::pair<std::size_t, std::size_t> kLines[] = {
    {J(Joint::RHip), J(Joint::RKnee)},       {J(Joint::RKnee), J(Joint::RAnkle)},     {J(Joint::RAnkle), S(Site::RHeel)},
    {S(Site::RHeel), S(Site::RToe)},         {J(Joint::RAnkle), S(Site::RToe)},       {J(Joint::LHip), J(Joint::LKnee)},
    {J(Joint::LKnee), J(Joint::LAnkle)},     {J(Joint::LAnkle), S(Site::LHeel)},      {S(Site::LHeel), S(Site::LToe)},
    {J(Joint::LAnkle), S(Site::LToe)},       {J(Joint::RHip), J(Joint::LHip)},        {J(Joint::HumanoidRoot), J(Joint::Vl5)},
    {J(Joint::Vl5), J(Joint::Skullbase)},    {J(Joint::RShoulder), J(Joint::LShoulder)}, {J(Joint::RShoulder), J(Joint::RElbow)},
    {J(Joint::RElbow), J(Joint::RWrist)},    {J(Joint::RWrist), S(Site::RHand)},      {J(Joint::LShoulder), J(Joint::LElbow)},
    {J(Joint::LElbow), J(Joint::LWrist)},    {J(Joint::LWrist), S(Site::LHand)},
};

}  // namespace

struct CrowdRenderer::Impl {
  CrowdOptions options;
  Crowd crowd;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPoints> points, heads;
  vtkNew<vtkPolyData> lines, head_data;
  std::vector<unsigned char> rgb;
  vtkNew<vtkUnsignedCharArray> pixels;

  explicit Impl(const CrowdOptions& o) : options(o) {
    CrowdSpec spec;
    spec.walkers = o.walkers;
    spec.duration = o.duration;
    spec.seed = o.seed;
    spec.scene = o.scene;
    spec.threads = o.threads;
    crowd = walk_crowd(spec);
    build();
  }

  // A lit surface of one colour from a source (the floor, the fountain's basin and water).
  void add_surface(vtkAlgorithm* source, const double colour[3], double ambient) {
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> a;
    a->SetMapper(m);
    a->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    a->GetProperty()->SetAmbient(ambient);
    a->GetProperty()->SetDiffuse(1.0 - ambient);
    renderer->AddActor(a);
  }

  // The plaza's fountain: a low stone basin with its water, which the lanes bend round.
  void add_fountain(double radius) {
    auto disc = [&](double r, double y0, double height, const double colour[3]) {
      vtkNew<vtkCylinderSource> c;
      c->SetRadius(r);
      c->SetHeight(height);
      c->SetCenter(0, y0 + 0.5 * height, 0);
      c->SetResolution(64);
      add_surface(c, colour, 0.5);
    };
    const double stone[3] = {0.70, 0.68, 0.64}, water[3] = {0.45, 0.66, 0.84};
    disc(radius, 0.0, 0.45, stone);
    disc(radius - 0.25, 0.0, 0.47, water);
  }

  void build() {
    window->SetDisplayId(x_display());
    window->SetOffScreenRendering(1);
    window->SwapBuffersOff();
    window->SetMultiSamples(0);
    window->SetSize(options.width, options.height);
    window->AddRenderer(renderer);
    renderer->SetBackground(0.86, 0.90, 0.95);
    const double half_width = crowd.half_width;
    const bool plaza = crowd.scene == CrowdScene::Plaza;
    // The floor under every walker all the way (a corridor's walls, if it had them, would stand at its
    // lanes' edges: the floor runs on along them).
    vtkNew<vtkPlaneSource> floor;
    const double z0 = plaza ? crowd.floor_z0 : -half_width, z1 = plaza ? crowd.floor_z1 : half_width;
    floor->SetOrigin(crowd.floor_x0, 0, z0);
    floor->SetPoint1(crowd.floor_x1, 0, z0);
    floor->SetPoint2(crowd.floor_x0, 0, z1);
    add_surface(floor, kGroundRgb, 0.6);
    if (plaza) add_fountain(crowd.fountain_radius);

    // Every walker's lines in one mesh, each walker in the colour of its age (20 years blue, 90 orange).
    const std::size_t n = crowd.walkers.size();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n * kPointsPerWalker));
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    auto age_colour = [](double age, unsigned char rgb_out[3]) {
      const double w = std::clamp((age - 20.0) / 70.0, 0.0, 1.0);
      const double young[3] = {31, 90, 180}, old[3] = {230, 120, 20};
      for (int k = 0; k < 3; ++k) rgb_out[k] = static_cast<unsigned char>(young[k] + w * (old[k] - young[k]));
    };
    for (std::size_t i = 0; i < n; ++i) {
      unsigned char c[3];
      age_colour(crowd.walkers[i].age, c);
      for (const auto& [a, b] : kLines) {
        const vtkIdType ids[2] = {static_cast<vtkIdType>(i * kPointsPerWalker + a), static_cast<vtkIdType>(i * kPointsPerWalker + b)};
        cells->InsertNextCell(2, ids);
        colours->InsertNextTypedTuple(c);
      }
    }
    lines->SetPoints(points);
    lines->SetLines(cells);
    lines->GetCellData()->SetScalars(colours);
    vtkNew<vtkPolyDataMapper> line_mapper;
    line_mapper->SetInputData(lines);
    line_mapper->SetScalarModeToUseCellData();
    line_mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> line_actor;
    line_actor->SetMapper(line_mapper);
    line_actor->GetProperty()->SetLineWidth(2.5f);
    line_actor->GetProperty()->LightingOff();
    renderer->AddActor(line_actor);

    // The heads: one sphere instanced at every head.
    heads->SetDataTypeToFloat();
    heads->SetNumberOfPoints(static_cast<vtkIdType>(n));
    vtkNew<vtkUnsignedCharArray> head_colours;
    head_colours->SetNumberOfComponents(3);
    for (std::size_t i = 0; i < n; ++i) {
      unsigned char c[3];
      age_colour(crowd.walkers[i].age, c);
      head_colours->InsertNextTypedTuple(c);
    }
    head_data->SetPoints(heads);
    head_data->GetPointData()->SetScalars(head_colours);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.1);
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    vtkNew<vtkGlyph3DMapper> glyphs;
    glyphs->SetInputData(head_data);
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->ScalingOff();
    glyphs->SetColorModeToDirectScalars();
    vtkNew<vtkActor> head_actor;
    head_actor->SetMapper(glyphs);
    renderer->AddActor(head_actor);

    vtkNew<vtkTextActor> title;
    title->SetInput(("A crowd of " + std::to_string(n) + (n == 1 ? " person" : " people") + ", 20 to 90 years, " +
                     (plaza ? "crossing a plaza round its fountain,\n" : "") +
                     "each walking as the model walks its age, height and preferred speed (colour: age, blue 20 to orange 90)")
                        .c_str());
    title->GetTextProperty()->SetFontSize(std::max(12, options.height / 45));
    title->GetTextProperty()->SetColor(0.15, 0.17, 0.22);
    title->GetTextProperty()->SetVerticalJustificationToTop();
    title->SetDisplayPosition(12, options.height - 10);
    renderer->AddActor2D(title);

    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 0.5, 0);
    if (plaza)
      cam->SetPosition(-8, 6 + 0.9 * half_width, 8 + 1.3 * half_width);
    else
      cam->SetPosition(-7, 7 + 0.35 * half_width, 9 + 1.6 * half_width);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(40);
    // The walkers' points hold nothing yet: posed first, so that no bounds (the clipping range, culling) are
    // taken from uninitialised memory (which left whole videos blank now and then).
    pose(0.0);
    renderer->ResetCameraClippingRange();
  }

  void pose(double t) {
    float* p = static_cast<float*>(points->GetVoidPointer(0));
    float* h = static_cast<float*>(heads->GetVoidPointer(0));
    for (std::size_t i = 0; i < crowd.walkers.size(); ++i) {
      const CrowdWalker& q = crowd.walkers[i];
      const Trial& tr = q.trial;
      const std::size_t f = frame_at(tr, t);
      auto place = [&](const glm::dvec3& a, float* out) {
        const glm::dvec3 d = q.place(a);
        for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(d[k]);
      };
      float* w = p + 3 * i * kPointsPerWalker;
      for (std::size_t j = 0; j < kJointCount; ++j) place(tr.joints[f][j], w + 3 * j);
      for (std::size_t s = 0; s < kSiteCount; ++s) place(tr.sites[f][s], w + 3 * (kJointCount + s));
      const glm::dvec3 base = tr.joints[f][index(Joint::Skullbase)], top = tr.sites[f][index(Site::HeadTop)];
      place(base + 0.55 * (top - base), h + 3 * i);
    }
    points->Modified();
    heads->Modified();
    lines->Modified();
    head_data->Modified();
  }
};

CrowdRenderer::CrowdRenderer(const CrowdOptions& options) : impl_(std::make_unique<Impl>(options)) {}
CrowdRenderer::~CrowdRenderer() = default;
int CrowdRenderer::width() const { return impl_->options.width; }
int CrowdRenderer::height() const { return impl_->options.height; }
double CrowdRenderer::walk_seconds() const { return impl_->crowd.walk_seconds; }

void CrowdRenderer::draw(double t) {
  impl_->pose(t);
  impl_->window->Render();
  clear_upper_vector_state();
}

const std::vector<unsigned char>& CrowdRenderer::grab_rgb() {
  Impl& m = *impl_;
  m.window->GetPixelData(0, 0, m.options.width - 1, m.options.height - 1, 0, m.pixels, 0);
  clear_upper_vector_state();
  m.rgb.assign(m.pixels->GetPointer(0), m.pixels->GetPointer(0) + m.pixels->GetNumberOfValues());
  return m.rgb;
}

void CrowdRenderer::save_png(const std::string& path) {
  const std::vector<unsigned char>& rgb = grab_rgb();
  std::vector<unsigned char> bgr;
  rgb_to_bgr(rgb, width(), height(), bgr);
  write_file_atomic(path, png_bytes(cv::Mat(height(), width(), CV_8UC3, bgr.data())));
}

}  // namespace agewalk
