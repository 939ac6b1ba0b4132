// agewalk-cli's arguments: the options every walking subcommand takes, subjects from --subject specs,
// range checks that word their messages as the loaders do, and the checks of an output before any work.
// Internal to the CLI.
#pragma once

#include "analysis/session.h"
#include "cli/commands.h"
#include "viz/renderer.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace agewalk::cli {

// A numeric range check whose message names the range as the loaders do ("must be in [0.3, 2.5], got 0.1").
CLI::Validator in_range(double lo, double hi);
CLI::Validator whole_in_range(double lo, double hi);
CLI::Validator names_something(const std::string& what);
CLI::Validator even_in_range(int lo, int hi);
// The folder a file is to be written in must exist and be writable: said up front, with the real cause.
void check_writable_folder(const std::string& path);
// The output's extension is one of `allowed` (".png"), else a LoadError saying `what`.
void check_extension(const std::string& path, const std::vector<std::string>& allowed, const std::string& what,
                     const std::string& option = "--output");
// Rendering needs an X server: said before anything is rendered, so that a bad run writes nothing.
void require_x_display(const char* what);
// A --subject spec ("label=old,age=80,speed=1.2") as subject number n; LoadError naming the key and range.
Subject parse_subject(const std::string& spec, int n);
void add_common(CLI::App* c, CommonArgs& o);
void add_views(CLI::App* c, ViewArgs& v);
// The session a command walks: the file's, with the command line's subjects and settings.
Session build_session(const CommonArgs& o);
// The session's views with the command line's choices.
RenderOptions view_options(const Session& session, const ViewArgs& v, int width, int height);
// "a,b, c" -> {"a", "b", "c"}
std::vector<std::string> split_list(const std::string& text);

}  // namespace agewalk::cli
