#include "engine/speed_law.h"

#include "engine/subject.h"

#include "engine/builtin_data.h"
#include "engine/error.h"
#include "engine/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace agewalk {

std::string_view name(Sex s) { return s == Sex::Female ? "female" : "male"; }

namespace {

// Fritsch-Carlson slopes of a monotone cubic through (x, y); one-sided at the ends.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  m[0] = d[0];
  m[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0) continue;
    const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
    m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  return m;
}

}  // namespace

SpeedLaw SpeedLaw::from_json_text(std::string_view text, const std::string& file) {
  const nlohmann::json j = parse_json(text, file);
  const JsonReader r = JsonReader::top(j, file, kFormat, {"format", "name", "description", "source", "ages", "female", "male"});
  SpeedLaw law;
  law.name_ = r.string("name");
  law.description_ = r.string_or("description", "");
  law.source_ = r.string_or("source", "");
  const JsonReader ages = r.at("ages");
  ages.expect_array(2, 64);
  for (std::size_t i = 0; i < ages.size(); ++i) {
    const double a = ages.at(i).number(0, 120);
    if (!law.ages_.empty() && !(a > law.ages_.back()))
      ages.at(i).fail("must be greater than the previous age (" + format_number(law.ages_.back()) + ")");
    law.ages_.push_back(a);
  }
  const char* sexes[2] = {"female", "male"};
  for (int s = 0; s < 2; ++s) {
    const JsonReader v = r.at(sexes[s]);
    v.expect_array(ages.size(), ages.size());
    for (std::size_t i = 0; i < v.size(); ++i) law.speeds_[s].push_back(v.at(i).number(SubjectLimits::kSpeedMin, SubjectLimits::kSpeedMax));
    law.slopes_[s] = pchip_slopes(law.ages_, law.speeds_[s]);
  }
  return law;
}


double SpeedLaw::speed(double age, Sex sex) const {
  const auto& y = speeds_[sex == Sex::Female ? 0 : 1];
  const auto& m = slopes_[sex == Sex::Female ? 0 : 1];
  if (age <= ages_.front()) return y.front();
  if (age >= ages_.back()) return y.back();
  std::size_t k = 0;
  while (ages_[k + 1] < age) ++k;
  const double h = ages_[k + 1] - ages_[k], s = (age - ages_[k]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y[k] + (s3 - 2 * s2 + s) * h * m[k] + (-2 * s3 + 3 * s2) * y[k + 1] +
         (s3 - s2) * h * m[k + 1];
}

}  // namespace agewalk
