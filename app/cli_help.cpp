#include "cli_help.h"

#include <algorithm>
#include <sstream>

namespace lf::app {
namespace {

/// The help's lines end here; defaults are right-aligned to it.
constexpr std::size_t kWidth = 100;
constexpr std::size_t kNameColumn = 20;  ///< from the row's indent to the description

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

/// The line in pieces of at most width characters, broken at spaces (a longer word stays whole).
/// The pieces after the first are indented as the line is, or, where it is a list entry ("  name
/// what it is", two spaces or more after the name), as the text after the name.
std::vector<std::string> wrap(const std::string& line, std::size_t width) {
  const std::size_t lead = std::min(line.find_first_not_of(' '), line.size());
  std::size_t hang = lead;
  const std::size_t name_end = line.find(' ', lead);
  if (name_end != std::string::npos && line.compare(name_end, 2, "  ") == 0) {
    hang = std::min(line.find_first_not_of(' ', name_end), line.size());
  }
  std::vector<std::string> out;
  std::string rest = line;
  while (rest.size() > width) {
    std::size_t cut = rest.rfind(' ', width);
    if (cut == std::string::npos || cut <= hang) cut = rest.find(' ', std::max(width, hang + 1));
    const std::size_t next = cut == std::string::npos ? cut : rest.find_first_not_of(' ', cut);
    if (next == std::string::npos) break;
    out.push_back(rest.substr(0, cut));
    rest = std::string(hang, ' ') + rest.substr(next);
  }
  out.push_back(rest);
  return out;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

/// A row: `left` (indent, names, value) then the description from `column` on, wrapped where its
/// text has newlines; tag ("(default 1)") right-aligned at the end of its last line, or on a line
/// of its own when it does not fit.
std::string row(const std::string& left, std::size_t column, const std::string& description,
                const std::string& tag) {
  std::vector<std::string> lines;
  std::size_t first_line_pieces = 0;  // the tag goes after the description's first line
  for (const auto& l : lines_of(description)) {
    for (auto& piece : wrap(l, kWidth - column)) lines.push_back(std::move(piece));
    if (first_line_pieces == 0) first_line_pieces = lines.size();
  }
  if (lines.empty()) lines.emplace_back();
  const std::string margin(column, ' ');
  std::vector<std::string> out;
  if (left.size() + 1 > column) {
    out.push_back(left);
    if (!lines.front().empty()) out.push_back(margin + lines.front());
  } else {
    out.push_back(pad(left, column) + lines.front());
  }
  for (std::size_t i = 1; i < lines.size(); ++i) out.push_back(margin + lines[i]);
  if (!tag.empty()) {
    const std::size_t at =
        out.size() - lines.size() + std::max<std::size_t>(first_line_pieces, 1) - 1;
    if (out[at].size() + 2 + tag.size() <= kWidth) {
      out[at] = pad(out[at], kWidth - tag.size()) + tag;
    } else {
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(at) + 1,
                 pad("", std::max(column, kWidth - tag.size())) + tag);
    }
  }
  std::string s;
  for (const auto& l : out) s += l.substr(0, l.find_last_not_of(' ') + 1) + "\n";
  return s;
}

std::string option_row(const CLI::Option& opt, std::size_t indent) {
  std::string names = opt.get_positional() ? opt.get_name(true, false) : opt.get_name(false, true);
  for (std::size_t at = names.find(','); at != std::string::npos; at = names.find(',', at + 2)) {
    names.replace(at, 1, ", ");
  }
  std::string left = std::string(indent, ' ') + names;
  if (!opt.get_positional() && opt.get_type_size() != 0 && !opt.get_type_name().empty()) {
    left += " " + opt.get_type_name();
  }
  const std::string def = opt.get_default_str();
  return row(left, indent + kNameColumn, opt.get_description(),
             def.empty() ? std::string() : "(default " + def + ")");
}

bool visible(const CLI::Option* o) { return !o->get_group().empty(); }

/// The app's positionals that have a description, under "arguments:".
std::string arguments(const CLI::App& app, std::size_t indent) {
  const auto positionals = app.get_options([](const CLI::Option* o) {
    return o->get_positional() && visible(o) && !o->get_description().empty();
  });
  std::string out = positionals.empty() || indent > 2 ? "" : "\narguments:\n";
  for (const auto* o : positionals) out += option_row(*o, indent);
  return out;
}

/// The app's options in the groups `main` picks (the default group "Options", or the others),
/// the help flag last. At a deeper indent (a command in its parent's list): without the group
/// names and the help flag.
std::string option_groups(const CLI::App& app, std::size_t indent, bool main) {
  std::ostringstream out;
  const bool titles = indent <= 2;
  const CLI::Option* help = titles ? app.get_help_ptr() : nullptr;
  for (const std::string& group : app.get_groups()) {
    if ((group == "Options") != main) continue;
    const auto opts = app.get_options([&](const CLI::Option* o) {
      return o->nonpositional() && visible(o) && o->get_group() == group && o != app.get_help_ptr();
    });
    const bool has_help = help && help->get_group() == group;
    if (opts.empty() && !has_help) continue;
    if (titles) out << "\n" << (group == "Options" ? "options" : group) << ":\n";
    for (const auto* o : opts) out << option_row(*o, indent);
    if (has_help) out << option_row(*help, indent);
  }
  return out.str();
}

std::string synopsis(const CLI::App& sub) {
  const HelpText* t = help_text(sub);
  return t && !t->synopsis.empty() ? t->synopsis : sub.get_name();
}

std::string commands(const CLI::App& app, bool expand) {
  const auto subs = app.get_subcommands(
      [](const CLI::App* s) { return !s->get_group().empty() && !s->get_name().empty(); });
  if (subs.empty()) return "";
  std::ostringstream out;
  out << "\ncommands:\n";
  for (const CLI::App* sub : subs) {
    out << row("  " + synopsis(*sub), 2 + kNameColumn, sub->get_description(), "");
    if (expand) {
      out << arguments(*sub, 6) << option_groups(*sub, 6, false) << option_groups(*sub, 6, true);
    }
  }
  return out.str();
}

}  // namespace

std::string HelpFormatter::make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const {
  std::ostringstream out;
  for (const auto& e : text_.examples) out << e << "\n";
  if (!text_.examples.empty()) out << "\n";
  for (std::size_t i = 0; i < text_.usage.size(); ++i) {
    out << (i == 0 ? "usage: " : "       ") << text_.usage[i] << "\n";
  }
  // A raw string may start on the line after its R"(: that newline is not a line of the help.
  auto paragraphs = [](const std::string& t) { return t.starts_with('\n') ? t.substr(1) : t; };
  if (!text_.about.empty()) out << "\n" << paragraphs(text_.about);
  out << arguments(*app, 2) << option_groups(*app, 2, false);
  out << commands(*app, text_.expand_commands);
  out << option_groups(*app, 2, true);
  if (!text_.footer.empty()) out << "\n" << paragraphs(text_.footer);
  return out.str();
}

const HelpText* help_text(const CLI::App& app) {
  const auto* f = dynamic_cast<const HelpFormatter*>(app.get_formatter().get());
  return f ? &f->text() : nullptr;
}

}  // namespace lf::app
