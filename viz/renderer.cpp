#include "viz/renderer.h"

#include "engine/atomic_file.h"

#include <vtkActor.h>
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkLine.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace agewalk {

namespace {

const unsigned char kRight[3] = {46, 160, 67};   // green, Vicon convention
const unsigned char kLeft[3] = {214, 60, 50};    // red
const unsigned char kTrunk[3] = {90, 100, 120};
const double kGround[3] = {0.93, 0.93, 0.90};

// Bones as joint-index pairs (or -1 - site index for sites), with their side colour.
struct Bone { int a, b; const unsigned char* colour; };
int site(Site s) { return -1 - static_cast<int>(index(s)); }
const Bone kBones[] = {
    {index(Joint::RHip), index(Joint::RKnee), kRight}, {index(Joint::RKnee), index(Joint::RAnkle), kRight},
    {index(Joint::RAnkle), site(Site::RHeel), kRight}, {site(Site::RHeel), site(Site::RToe), kRight},
    {index(Joint::RAnkle), site(Site::RToe), kRight},
    {index(Joint::LHip), index(Joint::LKnee), kLeft},   {index(Joint::LKnee), index(Joint::LAnkle), kLeft},
    {index(Joint::LAnkle), site(Site::LHeel), kLeft},   {site(Site::LHeel), site(Site::LToe), kLeft},
    {index(Joint::LAnkle), site(Site::LToe), kLeft},
    {index(Joint::RHip), index(Joint::LHip), kTrunk},   {index(Joint::HumanoidRoot), index(Joint::Vl5), kTrunk},
    {index(Joint::Vl5), index(Joint::Skullbase), kTrunk}, {index(Joint::Skullbase), site(Site::HeadTop), kTrunk},
    {index(Joint::RShoulder), index(Joint::LShoulder), kTrunk},
    {index(Joint::RShoulder), index(Joint::RElbow), kRight}, {index(Joint::RElbow), index(Joint::RWrist), kRight},
    {index(Joint::RWrist), site(Site::RHand), kRight},
    {index(Joint::LShoulder), index(Joint::LElbow), kLeft},  {index(Joint::LElbow), index(Joint::LWrist), kLeft},
    {index(Joint::LWrist), site(Site::LHand), kLeft},
};
constexpr int kBoneCount = sizeof(kBones) / sizeof(kBones[0]);

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

struct Renderer::Impl {
  const StudyResult& study;
  RenderOptions options;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> title_view;
  vtkNew<vtkTextActor> title;
  struct View {
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkPolyData> bones, joints, prints, trail, trail_shadow;
    vtkSmartPointer<vtkTextActor> label;
    vtkSmartPointer<vtkActor> head;
  };
  std::vector<View> views;
  std::vector<unsigned char> bgr;
  // Reads the frame just rendered; made once, and told not to render the window again.
  vtkNew<vtkWindowToImageFilter> grabber;
  // Joint-angle charts over the gait cycle along the bottom, one per angle, with each subject's mean
  // curve, its toe off (dashed) and a cursor at its current phase.
  struct Chart {
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkChartXY> chart;
    std::vector<vtkSmartPointer<vtkTable>> cursors;
    double ymin = 0, ymax = 1;
  };
  std::vector<Chart> charts;

  Impl(const StudyResult& s, const RenderOptions& o) : study(s), options(o) {
    window->SetOffScreenRendering(1);
    window->SetSize(o.width, o.height);
    window->SetMultiSamples(o.multisampling ? 4 : 0);
    const double title_h = 0.08;
    title_view->SetViewport(0, 1 - title_h, 1, 1);
    title_view->SetBackground(0.16, 0.18, 0.22);
    title->SetInput(study.title.c_str());
    title->GetTextProperty()->SetFontSize(std::max(12, o.height / 32));
    title->GetTextProperty()->SetColor(1, 1, 1);
    title->GetTextProperty()->SetJustificationToCentered();
    title->GetTextProperty()->SetVerticalJustificationToCentered();
    title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    title->SetPosition(0.5, 0.5);
    title_view->AddActor2D(title);
    window->AddRenderer(title_view);
    const int n = static_cast<int>(study.subjects.size());
    const double chart_h = o.charts ? 0.34 : 0.0;
    for (int i = 0; i < n; ++i) views.push_back(make_view(i, n, 1 - title_h, chart_h));
    grabber->SetInput(window);
    grabber->SetInputBufferTypeToRGB();
    grabber->ReadFrontBufferOff();
    grabber->ShouldRerenderOff();
    if (o.charts) {
      const Angle angles[] = {Angle::HipFlexionR, Angle::KneeFlexionR, Angle::AnkleFlexionR};
      const char* titles[] = {"Hip flexion (deg)", "Knee flexion (deg)", "Ankle dorsiflexion (deg)"};
      for (int c = 0; c < 3; ++c) charts.push_back(make_chart(angles[c], titles[c], c / 3.0, (c + 1) / 3.0, chart_h));
    }
  }

  // Subject colours in the charts (the skeletons use side colours).
  static void subject_colour(std::size_t i, unsigned char rgb[3]) {
    static const unsigned char k[4][3] = {{31, 90, 180}, {230, 120, 20}, {120, 60, 160}, {20, 140, 140}};
    for (int c = 0; c < 3; ++c) rgb[c] = k[i % 4][c];
  }

  // A vertical line across a chart at x, kept out of the legend; returns its two-row table.
  static vtkSmartPointer<vtkTable> vertical_line(Chart& c, double x, const unsigned char rgb[3], unsigned char alpha,
                                                 float width, bool dashed) {
    auto t = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> xs, ys;
    xs->SetName("x");
    ys->SetName("y");
    for (double y : {c.ymin, c.ymax}) {
      xs->InsertNextValue(x);
      ys->InsertNextValue(y);
    }
    t->AddColumn(xs);
    t->AddColumn(ys);
    vtkPlot* line = c.chart->AddPlot(vtkChart::LINE);
    line->SetInputData(t, 0, 1);
    line->SetColor(rgb[0], rgb[1], rgb[2], alpha);
    line->SetWidth(width);
    if (dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    line->SetLegendVisibility(false);
    return t;
  }

  Chart make_chart(Angle angle, const char* heading, double x0, double x1, double top) {
    Chart c;
    c.renderer = vtkSmartPointer<vtkRenderer>::New();
    c.renderer->SetViewport(x0, 0, x1, top);
    c.renderer->SetBackground(1, 1, 1);
    c.chart = vtkSmartPointer<vtkChartXY>::New();
    vtkNew<vtkContextScene> scene;
    vtkNew<vtkContextActor> actor;
    scene->AddItem(c.chart);
    actor->SetScene(scene);
    c.renderer->AddActor(actor);
    scene->SetRenderer(c.renderer);
    const int font = std::max(9, options.height / 60);
    c.chart->SetTitle(heading);
    c.chart->GetTitleProperties()->SetFontSize(font + 2);
    c.chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("gait cycle (%)");
    c.chart->GetAxis(vtkAxis::LEFT)->SetTitle("");
    for (int ax : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
      c.chart->GetAxis(ax)->GetTitleProperties()->SetFontSize(font);
      c.chart->GetAxis(ax)->GetLabelProperties()->SetFontSize(font);
    }
    c.chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    c.chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0, 100);
    c.ymin = 1e9;
    c.ymax = -1e9;
    for (const SubjectResult& s : study.subjects)
      for (double v : s.curves.mean[index(angle)]) c.ymin = std::min(c.ymin, v), c.ymax = std::max(c.ymax, v);
    const double pad = 0.08 * (c.ymax - c.ymin + 1);
    c.ymin -= pad;
    c.ymax += pad;
    c.chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    c.chart->GetAxis(vtkAxis::LEFT)->SetRange(c.ymin, c.ymax);
    for (std::size_t i = 0; i < study.subjects.size(); ++i) {
      const SubjectResult& s = study.subjects[i];
      unsigned char rgb[3];
      subject_colour(i, rgb);
      vtkNew<vtkTable> t;
      vtkNew<vtkDoubleArray> xs, ys;
      xs->SetName("cycle");
      ys->SetName(s.subject.subject.label.c_str());
      for (int k = 0; k <= 100; ++k) {
        xs->InsertNextValue(k);
        ys->InsertNextValue(s.curves.mean[index(angle)][static_cast<std::size_t>(k)]);
      }
      t->AddColumn(xs);
      t->AddColumn(ys);
      vtkPlot* line = c.chart->AddPlot(vtkChart::LINE);
      line->SetInputData(t, 0, 1);
      line->SetColor(rgb[0], rgb[1], rgb[2], 255);
      line->SetWidth(2.5);
      // Toe off, dashed; and a cursor at the current phase, moved each frame.
      vertical_line(c, s.curves.toe_off_pct[0], rgb, 160, 1.0, true);
      c.cursors.push_back(vertical_line(c, 0.0, rgb, 255, 2.0, false));
    }
    c.chart->SetShowLegend(true);
    c.chart->GetLegend()->GetLabelProperties()->SetFontSize(font);
    c.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    c.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    window->AddRenderer(c.renderer);
    return c;
  }

  // Moves each chart's cursors to the subjects' phases at time t (data stay, only two values change).
  void update_charts(double t) {
    for (Chart& c : charts)
      for (std::size_t i = 0; i < study.subjects.size(); ++i) {
        const Trial& tr = study.subjects[i].trial;
        if (tr.frames() == 0) continue;
        const std::size_t f = std::min(static_cast<std::size_t>(std::lround(t * tr.rate)), tr.frames() - 1);
        const double pct = 100.0 * tr.phase[f];
        vtkTable* cur = c.cursors[i];
        cur->SetValue(0, 0, pct);
        cur->SetValue(1, 0, pct);
        cur->Modified();
      }
  }

  View make_view(int i, int n, double top, double bottom) {
    View v;
    v.head = vtkSmartPointer<vtkActor>::New();
    v.renderer = vtkSmartPointer<vtkRenderer>::New();
    v.renderer->SetViewport(static_cast<double>(i) / n, bottom, static_cast<double>(i + 1) / n, top);
    v.renderer->SetBackground(0.97, 0.97, 0.98);
    v.renderer->SetBackground2(0.80, 0.86, 0.93);
    v.renderer->GradientBackgroundOn();
    const SubjectResult& s = study.subjects[static_cast<std::size_t>(i)];
    const double reach = s.trial.joints.empty() ? 10 : s.trial.joints.back()[0].x + 5;

    // Ground and a grid with metre marks.
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-5, 0, -1.5);
    plane->SetPoint1(reach, 0, -1.5);
    plane->SetPoint2(-5, 0, 1.5);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> ground;
    ground->SetMapper(pm);
    ground->GetProperty()->SetColor(kGround[0], kGround[1], kGround[2]);
    ground->GetProperty()->SetAmbient(0.9);  // the headlight grazes the ground, which looks dark otherwise
    ground->GetProperty()->SetDiffuse(0.15);
    v.renderer->AddActor(ground);
    vtkNew<vtkPoints> gp;
    vtkNew<vtkCellArray> gl;
    for (int x = -5; x <= static_cast<int>(reach); ++x) {
      const vtkIdType a = gp->InsertNextPoint(x, 0.001, -1.5), b = gp->InsertNextPoint(x, 0.001, 1.5);
      gl->InsertNextCell(2);
      gl->InsertCellPoint(a);
      gl->InsertCellPoint(b);
    }
    vtkNew<vtkPolyData> grid;
    grid->SetPoints(gp);
    grid->SetLines(gl);
    vtkNew<vtkPolyDataMapper> gm;
    gm->SetInputData(grid);
    vtkNew<vtkActor> ga;
    ga->SetMapper(gm);
    ga->GetProperty()->SetColor(0.72, 0.72, 0.70);
    ga->GetProperty()->SetLighting(false);
    v.renderer->AddActor(ga);

    // Skeleton: bones as tubes coloured by side, joints as spheres.
    v.bones = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> bp;
    bp->SetNumberOfPoints(2 * kBoneCount);
    vtkNew<vtkCellArray> bl;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    for (int b = 0; b < kBoneCount; ++b) {
      bl->InsertNextCell(2);
      bl->InsertCellPoint(2 * b);
      bl->InsertCellPoint(2 * b + 1);
      colours->InsertNextTypedTuple(kBones[b].colour);
    }
    v.bones->SetPoints(bp);
    v.bones->SetLines(bl);
    v.bones->GetCellData()->SetScalars(colours);
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputData(v.bones);
    tubes->SetRadius(0.022 * s.subject.body.dims().height / 1.75);
    tubes->SetNumberOfSides(10);
    tubes->CappingOn();
    vtkNew<vtkPolyDataMapper> tm;
    tm->SetInputConnection(tubes->GetOutputPort());
    tm->SetScalarModeToUseCellData();
    vtkNew<vtkActor> ta;
    ta->SetMapper(tm);
    v.renderer->AddActor(ta);
    v.joints = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> jp;
    jp->SetNumberOfPoints(kJointCount);
    v.joints->SetPoints(jp);
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(0.032 * s.subject.body.dims().height / 1.75);
    ball->SetThetaResolution(12);
    ball->SetPhiResolution(8);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(v.joints);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->ScalingOff();
    vtkNew<vtkPolyDataMapper> jm;
    jm->SetInputConnection(glyphs->GetOutputPort());
    vtkNew<vtkActor> ja;
    ja->SetMapper(jm);
    ja->GetProperty()->SetColor(0.25, 0.28, 0.34);
    v.renderer->AddActor(ja);

    // A head: a sphere over the skull base.
    vtkNew<vtkSphereSource> skull;
    skull->SetRadius(0.5 * s.subject.body.dims().head * 0.72);
    skull->SetThetaResolution(20);
    skull->SetPhiResolution(14);
    vtkNew<vtkPolyDataMapper> hm;
    hm->SetInputConnection(skull->GetOutputPort());
    v.head->SetMapper(hm);
    v.head->GetProperty()->SetColor(0.86, 0.72, 0.60);
    v.renderer->AddActor(v.head);

    // Footprints and the centre-of-mass trail with its ground projection, rebuilt as time goes on.
    v.prints = vtkSmartPointer<vtkPolyData>::New();
    v.trail = vtkSmartPointer<vtkPolyData>::New();
    v.trail_shadow = vtkSmartPointer<vtkPolyData>::New();
    for (auto* pd : {v.prints.Get(), v.trail.Get(), v.trail_shadow.Get()}) {
      vtkNew<vtkPolyDataMapper> m;
      m->SetInputData(pd);
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      if (pd == v.trail.Get()) {
        a->GetProperty()->SetColor(0.15, 0.35, 0.85);
        a->GetProperty()->SetLineWidth(3);
        a->GetProperty()->SetLighting(false);
      } else if (pd == v.trail_shadow.Get()) {
        a->GetProperty()->SetColor(0.55, 0.62, 0.80);
        a->GetProperty()->SetLineWidth(2);
        a->GetProperty()->SetLighting(false);
      } else {
        m->SetScalarModeToUseCellData();
        a->GetProperty()->SetLighting(false);
      }
      v.renderer->AddActor(a);
    }

    v.label = vtkSmartPointer<vtkTextActor>::New();
    const ResolvedSubject& r = s.subject;
    v.label->SetInput((r.subject.label + "\n" + fmt("%.0f", r.subject.age) + " years, " + std::string(name(r.subject.sex)) +
                       ", " + fmt("%.2f m", r.subject.height) + "\n" + fmt("%.2f m/s", s.metrics.speed_mps) + ", " +
                       fmt("%.0f steps/min", s.metrics.cadence_spm))
                          .c_str());
    v.label->GetTextProperty()->SetFontSize(std::max(11, options.height / 40));
    v.label->GetTextProperty()->SetColor(0.1, 0.1, 0.12);
    v.label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    v.label->GetTextProperty()->SetVerticalJustificationToTop();
    v.label->SetPosition(0.03, 0.96);
    v.renderer->AddActor2D(v.label);
    window->AddRenderer(v.renderer);
    return v;
  }

  // Position of joint or site k at fractional frame f of a trial.
  static glm::dvec3 point(const Trial& t, double f, int k) {
    const std::size_t n = t.frames();
    const double c = std::clamp(f, 0.0, static_cast<double>(n - 1));
    const auto i = static_cast<std::size_t>(std::floor(c));
    const std::size_t j = std::min(i + 1, n - 1);
    const double w = c - static_cast<double>(i);
    auto at = [&](std::size_t q) {
      return k >= 0 ? t.joints[q][static_cast<std::size_t>(k)] : t.sites[q][static_cast<std::size_t>(-1 - k)];
    };
    return at(i) + w * (at(j) - at(i));
  }

  void update(View& v, const SubjectResult& s, double t) {
    const Trial& tr = s.trial;
    if (tr.frames() == 0) return;
    const double f = t * tr.rate;
    vtkPoints* bp = v.bones->GetPoints();
    for (int b = 0; b < kBoneCount; ++b) {
      const glm::dvec3 a = point(tr, f, kBones[b].a), c = point(tr, f, kBones[b].b);
      bp->SetPoint(2 * b, a.x, a.y, a.z);
      bp->SetPoint(2 * b + 1, c.x, c.y, c.z);
    }
    bp->Modified();
    vtkPoints* jp = v.joints->GetPoints();
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const glm::dvec3 p = point(tr, f, static_cast<int>(j));
      jp->SetPoint(static_cast<vtkIdType>(j), p.x, p.y, p.z);
    }
    jp->Modified();

    // Footprints up to now, fading with age.
    vtkNew<vtkPoints> pp;
    vtkNew<vtkCellArray> pc;
    vtkNew<vtkUnsignedCharArray> pcol;
    pcol->SetNumberOfComponents(3);
    const double half = 0.5 * s.subject.body.dims().foot_width;
    for (const GaitEventRecord& e : tr.events) {
      if (!e.heel_strike || e.time > t) continue;
      const std::size_t q = static_cast<std::size_t>(std::min<int>(e.frame + 5, static_cast<int>(tr.frames()) - 1));
      const glm::dvec3 h = tr.sites[q][index(e.side == Side::Right ? Site::RHeel : Site::LHeel)];
      const glm::dvec3 o = tr.sites[q][index(e.side == Side::Right ? Site::RToe : Site::LToe)];
      vtkIdType ids[4] = {pp->InsertNextPoint(h.x, 0.002, h.z - half), pp->InsertNextPoint(o.x, 0.002, o.z - half),
                          pp->InsertNextPoint(o.x, 0.002, o.z + half), pp->InsertNextPoint(h.x, 0.002, h.z + half)};
      pc->InsertNextCell(4, ids);
      const double fade = std::clamp((t - e.time) / 8.0, 0.0, 0.85);
      const unsigned char* c = e.side == Side::Right ? kRight : kLeft;
      unsigned char mix[3];
      for (int k = 0; k < 3; ++k)
        mix[k] = static_cast<unsigned char>(c[k] + fade * (255 * kGround[k] - c[k]));
      pcol->InsertNextTypedTuple(mix);
    }
    v.prints->SetPoints(pp);
    v.prints->SetPolys(pc);
    v.prints->GetCellData()->SetScalars(pcol);

    // Centre-of-mass trail and its projection on the ground.
    vtkNew<vtkPoints> cp, sp;
    vtkNew<vtkCellArray> cl, sl;
    const int last = static_cast<int>(std::min<double>(f, static_cast<double>(tr.frames() - 1)));
    std::vector<vtkIdType> ids, sids;
    for (int k = 0; k <= last; k += 3) {
      const glm::dvec3& c = tr.com[static_cast<std::size_t>(k)];
      ids.push_back(cp->InsertNextPoint(c.x, c.y, c.z));
      sids.push_back(sp->InsertNextPoint(c.x, 0.003, c.z));
    }
    if (ids.size() >= 2) {
      cl->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      sl->InsertNextCell(static_cast<vtkIdType>(sids.size()), sids.data());
    }
    v.trail->SetPoints(cp);
    v.trail->SetLines(cl);
    v.trail_shadow->SetPoints(sp);
    v.trail_shadow->SetLines(sl);

    const glm::dvec3 a = point(tr, f, static_cast<int>(index(Joint::Skullbase)));
    const glm::dvec3 b = point(tr, f, site(Site::HeadTop));
    const glm::dvec3 hc = a + 0.55 * (b - a);
    v.head->SetPosition(hc.x, hc.y, hc.z);

    // Side view, following the walker.
    const glm::dvec3 root = point(tr, f, 0);
    vtkCamera* cam = v.renderer->GetActiveCamera();
    const double h = s.subject.body.dims().height;
    cam->SetFocalPoint(root.x, 0.5 * h, 0);
    cam->SetPosition(root.x - 0.6, 0.62 * h, 2.6 * h);  // from the right: walking left to right
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(32);
    v.renderer->ResetCameraClippingRange();
  }
};

Renderer::Renderer(const StudyResult& study, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(study, options)) {}
Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->options.width; }
int Renderer::height() const { return impl_->options.height; }

void Renderer::draw(double t) {
  for (std::size_t i = 0; i < impl_->views.size(); ++i) impl_->update(impl_->views[i], impl_->study.subjects[i], t);
  impl_->update_charts(t);
  impl_->window->Render();
}

const std::vector<unsigned char>& Renderer::grab_bgr() {
  vtkWindowToImageFilter* grab = impl_->grabber;
  grab->Modified();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int w = dims[0], h = dims[1];
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  std::vector<unsigned char>& out = impl_->bgr;
  out.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (int y = 0; y < h; ++y) {
    const unsigned char* row = src + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) * 3;  // bottom-up
    unsigned char* dst = out.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3;
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = row[3 * x + 2];
      dst[3 * x + 1] = row[3 * x + 1];
      dst[3 * x + 2] = row[3 * x];
    }
  }
  return out;
}

void Renderer::save_png(const std::string& path) {
  vtkWindowToImageFilter* grab = impl_->grabber;
  grab->Modified();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                           static_cast<std::size_t>(bytes->GetNumberOfTuples())));
}

double study_duration(const StudyResult& study) {
  double d = 0;
  for (const SubjectResult& s : study.subjects)
    if (!s.trial.time.empty()) d = std::max(d, s.trial.time.back());
  return d;
}

}  // namespace agewalk
