// One walker's solid body: limbs as tapered tubes, an ellipsoid chest, pelvis and head, hands, shoes in the
// side colours (right green, left red) with flat soles on the floor, and a soft shadow under the body. Sized
// from the subject's segment lengths and height (girths as fractions of height, a little different by sex),
// clothed in the subject's own colour, posed from its trial like the skeleton it can be drawn over.
// Internal to viz (the scene view holds one per walker when the body is shown).
#pragma once

#include "analysis/study.h"
#include "viz/posed_mesh.h"
#include "viz/views.h"

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace agewalk {

// The walkway's colour (unlit). The body's shadow and the scene's fading footprints are blended into it
// rather than drawn translucent: one translucent actor in a view costs the software rasteriser a third of
// the frame rate (VTK's order-independent translucency pass fills the whole viewport).
constexpr double kGroundRgb[3] = {0.93, 0.93, 0.90};

class BodyFigure {
 public:
  BodyFigure(vtkRenderer* renderer, const SubjectResult& subject, std::size_t index, const Style& style, double opacity,
             double lane_z);
  // Sizes it for a subject whose body changed.
  void resize(const SubjectResult& subject);
  // Poses it at fractional frame f of the trial, moved forward by dx (a ghost walks in another's place).
  void pose(const Trial& trial, double f, double dx);

 private:
  double lane_z_ = 0;
  // Girths (radii, m) and the torso's, head's, hands' and shoes' sizes for this subject.
  struct Sizes {
    double thigh_top = 0, knee = 0, calf = 0, ankle = 0, shoulder = 0, elbow = 0, wrist = 0, neck = 0, waist = 0;
    double chest_depth = 0, chest_width = 0, pelvis_width = 0, pelvis_depth = 0, pelvis_height = 0;
    double hand_width = 0, hand_thickness = 0, foot_width = 0, shoe_height = 0, toe_height = 0, heel_margin = 0;
    double shadow_length = 0, shadow_width = 0;
  } size_;
  PosedMesh mesh_;
  std::vector<std::size_t> tubes_, balls_;  // the mesh's parts: each limb, each joint's ball
  std::size_t chest_ = 0;                   // then chest, belly, pelvis, head, hands, shoes
  std::vector<double> radii_;               // each limb point's radius, then each ball's
  vtkSmartPointer<vtkActor> shadow_;
};

}  // namespace agewalk
