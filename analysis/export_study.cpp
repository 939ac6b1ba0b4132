#include "analysis/export_study.h"

#include "analysis/export.h"
#include "engine/atomic_file.h"
#include "engine/error.h"

#include <algorithm>
#include <cctype>
#include <sys/stat.h>
#include <set>

namespace agewalk {

namespace {

// The extension of a path's last component, without the dot ("" if none).
std::string extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot + 1 == path.size()) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

const std::vector<std::string>& export_formats() {
  static const std::vector<std::string> formats = {"json", "csv", "bvh", "mot", "grf", "c3d"};
  return formats;
}

std::string file_name_part(const std::string& label) {
  std::string out;
  for (unsigned char c : label) {
    const bool refused = c < 0x20 || c == 0x7f || c == '/' || c == '\\' || c == ':' || c == '*' || c == '?' ||
                         c == '"' || c == '<' || c == '>' || c == '|';
    out += refused ? '_' : static_cast<char>(c);  // bytes of UTF-8 sequences (>= 0x80) are kept whole
  }
  // File systems take 255 bytes a name: keep the label's first 120, cut at a character boundary.
  if (out.size() > 120) {
    std::size_t cut = 120;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;
    out.resize(cut);
  }
  // No hidden files, no "." or "..".
  while (!out.empty() && (out.front() == '.' || out.front() == ' ')) out.erase(out.begin());
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? "subject" : out;
}

std::vector<std::string> export_paths(const std::string& path, const std::vector<std::string>& labels) {
  if (labels.size() <= 1) return std::vector<std::string>(labels.size(), path);
  const std::string ext = extension(path);
  const std::string stem = ext.empty() ? path : path.substr(0, path.size() - ext.size() - 1);
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (const std::string& label : labels) {
    const std::string base = stem + "-" + file_name_part(label);
    std::string candidate = base;
    for (int n = 2; taken.count(candidate); ++n) candidate = base + "-" + std::to_string(n);
    taken.insert(candidate);
    out.push_back(ext.empty() ? candidate : candidate + path.substr(path.size() - ext.size() - 1));
  }
  return out;
}

std::vector<ExportedFile> export_study(const StudyResult& study, const std::string& format, const std::string& path) {
  const auto& formats = export_formats();
  if (std::find(formats.begin(), formats.end(), format) == formats.end())
    throw LoadError("--to", "", "must be one of json, csv, bvh, mot, grf, c3d, got '" + format + "'");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw LoadError(path, "", "is a folder: name a file in it (one per subject is written beside that name)");
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw LoadError(path, "", "is a device, pipe or socket, not a file: name a file (one per subject is written "
                              "beside that name)");
  const std::string ext = extension(path);
  const std::string own = format == "grf" ? "mot" : format;  // external loads are an OpenSim .mot file
  if (!ext.empty() && ext != own && std::find(formats.begin(), formats.end(), ext) != formats.end())
    throw LoadError(path, "", "is a ." + ext + " name for a " + format + " export: name it *." + own);
  if (format == "json") {
    write_file_atomic(path, metrics_json(study));
    return {{path, 0, "", ""}};
  }
  // A recorded trial holds markers, not a skeleton's rotations, and forces only where a foot is on a plate:
  // BVH, C3D and the external loads are written for the simulated subjects only (a recorded one's file is the
  // lab's own; each one left out is said), and a study of recorded trials alone is refused.
  const bool simulated_only = format == "bvh" || format == "c3d" || format == "grf";
  std::vector<std::size_t> exported;
  for (std::size_t i = 0; i < study.subjects.size(); ++i)
    if (!(simulated_only && study.subjects[i].trial.recorded)) exported.push_back(i);
  if (exported.empty())
    throw LoadError(study.subjects.front().subject.subject.trial, "", "is a recorded trial: a " + format +
                    " export is written for simulated subjects only (its joint rotations are the model's); "
                    "export it as csv, json or mot, or use the file itself");
  std::vector<std::string> labels;
  for (std::size_t i : exported) labels.push_back(study.subjects[i].subject.subject.label);
  const std::vector<std::string> paths = export_paths(path, labels);
  // One file per subject, as a set (write_files_atomic): all are written to temporary files, then renamed
  // into place together, so that a failed export leaves every subject's file as it was rather than some new
  // beside others stale. A folder in the way is said before anything is written.
  for (const std::string& p : paths)
    if (::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw WriteError(p + ": cannot write the file: a folder of that name is in the way (nothing was written)");
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<ExportedFile> written;
  for (std::size_t k = 0; k < exported.size(); ++k) {
    const SubjectResult& s = study.subjects[exported[k]];
    files.emplace_back(paths[k], format == "csv"   ? timeseries_csv(s)
                                 : format == "bvh" ? bvh(s)
                                 : format == "mot" ? mot(s)
                                 : format == "grf" ? grf_mot(s)
                                                   : c3d(s));
    written.push_back({paths[k], s.trial.frames(), "", s.subject.subject.label});
  }
  write_files_atomic(files);
  for (std::size_t i = 0; i < study.subjects.size(); ++i)
    if (std::find(exported.begin(), exported.end(), i) == exported.end())
      written.push_back({"", 0, study.subjects[i].subject.subject.label + " is a recorded trial: not written as " + format, ""});
  return written;
}

}  // namespace agewalk
