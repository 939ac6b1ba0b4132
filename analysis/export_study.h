// The "export a study" use case, the same for the CLI and the app: which file each subject goes to, in
// which format, written atomically.
#pragma once

#include "analysis/study.h"

#include <string>
#include <vector>

namespace agewalk {

// Export formats: "json" (the metrics of every subject, one file), "csv" (time series), "bvh", "mot",
// "grf" (OpenSim external loads, a .mot file), "c3d" (one file per subject).
const std::vector<std::string>& export_formats();

// A label as part of a file name: letters of any script are kept; path separators, control characters
// and the characters file systems refuse become '_'; an empty result becomes "subject".
std::string file_name_part(const std::string& label);

// The files a per-subject export writes for `path`: PATH itself for one subject, else PATH with
// "-LABEL" before its extension; labels that come out alike get "-2", "-3", ..., so no two subjects ever
// share a file.
std::vector<std::string> export_paths(const std::string& path, const std::vector<std::string>& labels);

struct ExportedFile {
  std::string path;
  std::size_t frames = 0;  // 0 for the metrics file
  std::string note;        // for a subject left out (path empty): why
  std::string label;       // the subject written (empty for the metrics file)
};

// Writes the study in `format` to `path` (one file per subject as a set: all to temporary files, then all
// renamed into place, see write_files_atomic). Throws LoadError
// for an unknown format, or a file name whose extension names another format (a CSV is never written
// under a .json name); write errors name the file and the reason.
std::vector<ExportedFile> export_study(const StudyResult& study, const std::string& format, const std::string& path);

}  // namespace agewalk
