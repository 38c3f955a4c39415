#include "cli/parameter_flags.hpp"

#include <stdexcept>

namespace gp::cli {
namespace {

using Kind = ParameterDefault::Kind;

bool negative_flag(const ParameterSpec& p) { return p.type == ParameterType::boolean && p.flag.starts_with("--no-"); }

// "Volume fraction, kept through the defect step (d; in (0, L/2])".
std::string help_text(const ParameterSpec& p) {
  std::string doc(p.doc);
  if (!doc.empty()) doc[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(doc[0])));
  if (negative_flag(p)) doc = "Turn off: " + std::string(p.doc);
  std::string details;
  if (!p.unit.empty()) details = std::string(p.unit);
  if (const std::string range = range_text(p); !range.empty())
    details += (details.empty() ? "" : "; ") + (range.front() == '(' || range.front() == '[' ? "in " + range : range);
  if (!p.choices.empty() && p.type == ParameterType::choice) {
    std::string list;
    for (const std::string& c : p.choices) list += (list.empty() ? "" : ", ") + c;
    details += (details.empty() ? "" : "; ") + std::string("one of ") + list;
  }
  if (p.fallback.kind == Kind::preset) details += (details.empty() ? "" : "; ") + std::string("default from --accuracy's preset");
  if (p.fallback.kind == Kind::rule) details += (details.empty() ? "" : "; ") + std::string("default: ") + std::string(p.fallback.rule);
  return details.empty() ? doc : doc + " (" + details + ")";
}

// A value as typed on the command line: 0.742, 1e-4,1e-3, linear.
std::string flag_text(const ParameterValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    std::string out;
    for (double x : *list) out += (out.empty() ? "" : ",") + display_text(x);
    return out;
  }
  return display_text(v);
}

std::string default_text(const ParameterSpec& p) {
  const std::string preset = Workflow{}.accuracy;
  if (p.fallback.kind == Kind::field) return flag_text(p.get(Workflow{}));
  if (p.fallback.kind == Kind::preset)
    return flag_text(default_value(p, *accuracy_preset(preset))) + " (preset " + preset + ")";
  return "";
}

const char* type_label(const ParameterSpec& p) {
  switch (p.type) {
    case ParameterType::integer: return "INTEGER";
    case ParameterType::number: return "NUMBER";
    case ParameterType::numbers: return "LIST";
    case ParameterType::choice: return "CHOICE";
    default: return "TEXT";
  }
}

}  // namespace

ParameterFlags::ParameterFlags(CLI::App& app, Command command) {
  for (const ParameterSpec& p : parameters()) {
    if (!(p.commands & command)) continue;
    auto flag = std::make_unique<Flag>();
    flag->spec = &p;
    const std::string name(p.flag);
    if (p.type == ParameterType::boolean) {
      flag->option = app.add_flag(name, flag->present, help_text(p));
    } else {
      flag->option = app.add_option(name, flag->text, help_text(p));
      const std::string shown = default_text(p);
      if (!shown.empty()) flag->option->default_str(shown);
      flag->option->type_name(type_label(p));
    }
    flags_.push_back(std::move(flag));
  }
}

const ParameterFlags::Flag* ParameterFlags::find(std::string_view name) const {
  for (const auto& f : flags_)
    if (f->spec->name == name) return f.get();
  return nullptr;
}

Origin ParameterFlags::origin(std::string_view name) const {
  const Flag* f = find(name);
  if (!f) throw std::logic_error("no flag for parameter " + std::string(name));
  return {"", std::string(f->spec->flag)};
}

void ParameterFlags::show_default(std::string_view name, const std::string& text) {
  const Flag* f = find(name);
  if (!f) throw std::logic_error("no flag for parameter " + std::string(name));
  f->option->default_str(text);
}

std::optional<ParameterValue> ParameterFlags::value(std::string_view name) const {
  const Flag* f = find(name);
  if (!f || f->option->count() == 0) return std::nullopt;
  if (f->spec->type == ParameterType::boolean) return !negative_flag(*f->spec);
  std::string problem;
  auto v = parse_parameter_text(*f->spec, f->text, problem);
  if (!v) origin(name).fail(problem);
  return v;
}

void ParameterFlags::apply(Workflow& w, const AccuracyPreset& preset, const BoxContext& box) const {
  for (const auto& f : flags_) {
    const ParameterSpec& p = *f->spec;
    const auto given = value(p.name);
    if (given) {
      // Fixed bounds before setting: a choice is not kept as text in its struct, so a word
      // outside the list (--method foo, --baseline zero) could not be caught afterwards.
      if (const auto q = range_problem(p, *given, {})) origin(p.name).fail(q->problem, q->element);
      p.set(w, *given);
    } else if (p.fallback.kind == Kind::preset)
      p.set(w, default_value(p, preset));
    if (p.fallback.kind == Kind::rule && !given) continue;
    if (const auto q = range_problem(p, p.get(w), box)) {
      if (given) origin(p.name).fail(q->problem, q->element);
      origin(p.name).fail("the default " + display_text(p.get(w)) + " does not fit: " + q->problem + "; give " +
                              std::string(p.flag),
                          q->element);
    }
  }
}

std::vector<std::string> ParameterFlags::overrides() const {
  std::vector<std::string> out;
  for (const auto& f : flags_)
    if (const auto v = value(f->spec->name)) {
      // Fixed bounds here, so that the message names the flag; those in L with the workflow.
      if (const auto q = range_problem(*f->spec, *v, {})) origin(f->spec->name).fail(q->problem, q->element);
      // TOML syntax; a string quoted as TOML wants it (quote_text() cuts long text, so not that).
      std::string text = display_text(*v);
      if (const auto* s = std::get_if<std::string>(&*v)) {
        text = "\"";
        for (char c : *s) text += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
        text += "\"";
      }
      out.push_back(std::string(f->spec->name) + "=" + text);
    }
  return out;
}

}  // namespace gp::cli
