// Populations across the lifespan: a cohort of simulated adults per decade and sex, their bodies and speeds
// drawn from published distributions (data/populations/*.population.json), each walked and measured as a
// gait lab measures a subject, and every metric summarised per decade and sex (mean, SD, 5th and 95th
// percentiles). Model output: what the walking model predicts for such a cohort, not measured data.
#pragma once

#include "analysis/study.h"
#include "engine/pattern.h"
#include "engine/data_file.h"

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace agewalk {

// Where a cohort's bodies and speeds come from: per sex, groups at their mean ages (height mean and SD, the
// between-person SD of leg length over height, the coefficient of variation of comfortable speed), passed
// linearly between the groups' ages and held beyond them.
class Population : public DataFile<Population> {
 public:
  static constexpr const char* kFormat = "agewalk-population/1";
  static constexpr FileKind kFile{".population.json", "population", "population"};
  static Population from_json_text(std::string_view text, const std::string& file);

  struct Group {
    Sex sex = Sex::Female;
    int n = 0;
    double age = 0, height_mean = 0, height_sd = 0, leg_ratio_sd = 0, speed_cv = 0;
  };
  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<Group>& groups() const { return groups_; }
  // The distribution's parameters at an age, for a sex (interpolated between its groups).
  Group at(double age, Sex sex) const;

 private:
  std::string name_, description_, source_;
  std::vector<Group> groups_;
};

struct PopulationOptions {
  int age_from = 20, age_to = 90;  // decades [from, to): 20:90 is seven decades, 20-29 ... 80-89
  int per_decade = 1000;           // subjects per decade, split evenly between the sexes when both
  bool female = true, male = true;
  bool preferred_speed = true;     // else everyone at `speed`
  double speed = 1.2;              // m/s
  std::uint32_t seed = 1;
  int strides = 10;
  int threads = 0;                 // 0: one per core
  std::string population = "fukuchi-2018", pattern = "normative", speed_law = "bohannon-andrews-2011";
};

// A metric's summary over one decade and sex: mean, SD, 5th and 95th percentiles (NaN where no subject
// has a value).
struct MetricSummary {
  double mean = 0, sd = 0, p5 = 0, p95 = 0;
};

struct CohortRow {
  int decade = 20;  // 20 for 20-29
  Sex sex = Sex::Female;
  int subjects = 0, refused = 0;  // walked, and drawn but unable to walk at the speed, or out of range (drawn again)
  double age_mean = 0, height_mean = 0, height_sd = 0;
  std::vector<MetricSummary> metrics;  // one per metric_table() entry
};

struct PopulationResult {
  PopulationOptions options;
  std::string population_source;
  std::vector<CohortRow> rows;  // by decade, female first
  double seconds = 0;           // the simulation's wall time
};

// One person drawn from the population: an age in [age_lo, age_hi), the height, leg length and (for a
// preferred speed) speed of that age and sex, as simulate_population draws them. False when the draw falls
// outside the model's range (SubjectLimits), or when the body cannot walk at the speed (walking_problem): draw again.
bool draw_person(const Population& population, const SpeedLaw& law, const Pattern& pattern, double age_lo, double age_hi,
                 Sex sex, std::mt19937& rng, Subject& subject, const PopulationOptions& options = {});

// Throws std::invalid_argument for options outside their ranges (naming the option), LoadError for a
// population, pattern or speed law that does not load.
PopulationResult simulate_population(const PopulationOptions& options);

std::string population_table(const PopulationResult& r);
std::string population_json(const PopulationResult& r);
std::string population_csv(const PopulationResult& r);

}  // namespace agewalk
