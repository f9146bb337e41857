// `safegym info ID [--json]`: everything the registry knows about one env (built with the parameters in ID).
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/env_json.h"
#include "apps/text_format.h"
#include <safegym/rendering.h>

namespace safegym::cli {
namespace {

constexpr std::size_t kLineWidth = 100;
constexpr std::size_t kFieldLabelWidth = 20;

// Word-wrap `text` to kLineWidth columns. The caller has printed the first `first_column` columns of the
// first line; continuation lines start with `indent` spaces.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t first_column) {
  std::istringstream words(text);
  std::string result;
  std::string word;
  std::size_t column = first_column;
  bool line_start = true;
  while (words >> word) {
    if (!line_start && column + 1 + word.size() > kLineWidth) {
      result += "\n" + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      result += ' ';
      ++column;
    }
    result += word;
    column += word.size();
    line_start = false;
  }
  return result;
}

// "  label   value", the value starting `label_width` columns after the indent and wrapped under itself.
void print_field(std::ostream& out, std::size_t indent, std::size_t label_width, const std::string& label,
                 const std::string& value) {
  const std::size_t value_column = indent + label_width;
  std::string line = std::string(indent, ' ') + label;
  line.resize(value_column, ' ');
  out << line << wrapped(value, value_column, value_column) << "\n";
}

// Wide enough for the longest name plus two spaces.
template <typename Items, typename Name>
std::size_t widest_label(const Items& items, Name name_of) {
  std::size_t width = 0;
  for (const auto& item : items) width = std::max(width, name_of(item).size() + 2);
  return width;
}

// "top, track, vision (videos at 50 fps)", for `safegym render --camera`.
std::string cameras_text(const Env& env) {
  const render::Renderable* drawable = render::find_renderable(env);
  if (!drawable) return "none (this env does not draw itself)";
  return join(drawable->cameras(), ", ") + " (videos at " + format_number(drawable->frames_per_second()) + " fps)";
}

void print_info(std::ostream& out, const Env& env) {
  const EnvSpec& spec = env.spec();
  out << spec.full_id() << "\n  " << wrapped(spec.description, 2, 2) << "\n\n";
  print_field(out, 2, kFieldLabelWidth, "reward", spec.reward_description);
  print_field(out, 2, kFieldLabelWidth, "cost", spec.cost_description);
  const bool dict = std::holds_alternative<Dict>(env.observation_space());
  print_field(out, 2, kFieldLabelWidth, "observation space",
              dict ? "Dict of " + std::to_string(env.observation_parts().all().size()) + " parts (below)"
                   : describe(env.observation_space()));
  print_field(out, 2, kFieldLabelWidth, "action space", describe(env.action_space()));
  print_field(out, 2, kFieldLabelWidth, "info names", join(env.info_names(), ", "));
  print_field(out, 2, kFieldLabelWidth, "max episode steps", std::to_string(spec.max_episode_steps));
  print_field(out, 2, kFieldLabelWidth, "cost limit", format_number(spec.cost_limit));
  print_field(out, 2, kFieldLabelWidth, "reference gamma", format_number(spec.reference_gamma));
  print_field(out, 2, kFieldLabelWidth, "hard constraint", hard_constraint_text(spec.hard_constraint));
  print_field(out, 2, kFieldLabelWidth, "render cameras", cameras_text(env));

  if (dict) {
    out << "\n  observation parts (dtype, shape, bounds)\n";
    const auto& entries = std::get<Dict>(env.observation_space()).entries;
    const std::size_t part_width = widest_label(entries, [](const DictEntry& e) { return e.name; });
    for (const DictEntry& entry : entries) {
      print_field(out, 4, part_width, entry.name, std::string(to_string(entry.box.dtype)) + ", " + describe(entry.box));
    }
  }
  out << "\n  observation layout (offset, size)" << (dict ? " of the float64 parts" : "") << "\n";
  const std::size_t slice_width = widest_label(env.observation_layout(), [](const ObsSlice& s) { return s.name; });
  for (const ObsSlice& slice : env.observation_layout()) {
    print_field(out, 4, slice_width, slice.name, std::to_string(slice.offset) + ", " + std::to_string(slice.size));
  }

  out << "\n  parameters (pass as ID(key=value,...))\n";
  const std::size_t param_width = widest_label(spec.param_specs, [](const ParamSpec& p) { return p.name; });
  for (const ParamSpec& param : spec.param_specs) {
    std::string summary = std::string(type_name(param.type)) + ", default " + to_string(param.default_value) +
                          ", value " + to_string(spec.param(param.name));
    if (const std::string restriction = param_restriction(param); !restriction.empty()) summary += ", " + restriction;
    print_field(out, 4, param_width, param.name, summary);
    print_field(out, 4, param_width, "", param.doc);
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto* command = app.add_subcommand("info", "Describe one environment: task, spaces, observation layout, limits, "
                                             "parameters.");
  struct Options {
    std::string id;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  command->add_option("ID", options->id, "Env id, optionally with parameters: 'SafetyHovership-v0(task=none)'")
      ->required();
  command->add_flag("--json", options->json, "Print one JSON document (fields in docs/cli.md)");
  command->callback([options] {
    const auto env = make(options->id);
    if (options->json) {
      std::cout << env_info_json(*env).dump(2) << "\n";
    } else {
      print_info(std::cout, *env);
    }
  });
}

}  // namespace safegym::cli
