// Image baselines for the tests: a PNG read as VTK image data, and vtkImageDifference's thresholded error
// between two pictures (the comparison VTK's own regression tests use).
#pragma once

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <string>

namespace agewalk::test {

inline vtkSmartPointer<vtkImageData> read_png(const std::string& path) {
  vtkNew<vtkPNGReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(r->GetOutput());
  return img;
}

// The error summed over the pixels whose difference exceeds vtkImageDifference's per-pixel threshold,
// after 3x3 averaging and allowing a shift of two pixels; the difference picture is written to diff_png
// when one is named.
inline double image_difference(vtkImageData* a, vtkImageData* b, const std::string& diff_png = "") {
  vtkNew<vtkImageDifference> d;
  d->SetInputData(a);
  d->SetImageData(b);
  d->Update();
  if (!diff_png.empty()) {
    vtkNew<vtkPNGWriter> w;
    w->SetInputConnection(d->GetOutputPort());
    w->SetFileName(diff_png.c_str());
    w->Write();
  }
  return d->GetThresholdedError();
}

}  // namespace agewalk::test
