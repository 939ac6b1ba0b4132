// The fit behind the built-in normative pattern: the shape of Winter's stride for hip, knee and ankle
// flexion, speed effects for the slow and fast ends, and the stride law refitted to the young adults
// of Fukuchi et al. 2018. `agewalk-cli fit-normative` runs it and writes the pattern file, so the
// built-in data can be recomputed from the published data at any time.
#pragma once

#include "analysis/reference_data.h"

#include <string>

namespace agewalk {

struct NormativeFitReport {
  double winter_rv = 0;             // Winter's normalised speed (speed / hip height)
  double winter_stance = 0;
  StrideLawFit stride_law;          // young adults of Fukuchi
  double support_intercept = 0;     // with the classic slope 0.752, through Winter's stance
  std::string pattern_json;         // the normative pattern file
};

// winter_path: WinterTableA1.txt; fukuchi_path: h2a_allspeeds_43subs.csv.
NormativeFitReport fit_normative_pattern(const std::string& winter_path, const std::string& fukuchi_path);

// Pearson correlation and RMS difference of two equally long series.
double correlation(const std::vector<double>& a, const std::vector<double>& b);
double rms_difference(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace agewalk
