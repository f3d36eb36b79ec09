#include "cli_app.h"

#include <iostream>
#include <memory>
#include <optional>

#include "cli_args.h"
#include "lf/core/input_error.h"

namespace lf::app {
namespace {

/// "rig scan" for `linefocus rig scan`, "" for linefocus itself.
std::string command_path(const CLI::App& app) {
  std::string path;
  for (const CLI::App* a = &app; a->get_parent() != nullptr; a = a->get_parent()) {
    path = a->get_name() + (path.empty() ? "" : " " + path);
  }
  return path;
}

std::string see_help(const CLI::App& app) {
  const std::string path = command_path(app);
  return " (see 'linefocus " + (path.empty() ? "" : path + " ") + "--help')";
}

std::vector<const CLI::App*> visible_commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); });
}

/// Refuses what the parse of app left over: an option it does not have, an argument too many
/// (or, where app has commands, a name that is none of them).
void check_leftovers(const CLI::App& app) {
  for (const std::string& arg : app.remaining(false)) {
    if (arg == "--") continue;  // CLI11 keeps the marker after the arguments it ended
    const std::string path = command_path(app);
    const std::string prefix = path.empty() ? "" : path + ": ";
    if (arg.size() > 1 && arg.front() == '-') {
      throw InputError("unknown option " + arg + see_help(app));
    }
    if (!visible_commands(app).empty()) {
      throw InputError(prefix + "unknown command '" + arg + "'" + see_help(app));
    }
    const HelpText* help = help_text(app);
    throw InputError(
        "unexpected argument " + arg +
        (help && !help->usage.empty() ? " (usage: " + help->usage.front() + ")" : see_help(app)));
  }
}

/// The deepest command the parse reached, for the hint after a parse error.
const CLI::App& deepest_parsed(const CLI::App& root) {
  const CLI::App* app = &root;
  for (auto subs = app->get_subcommands(); !subs.empty(); subs = app->get_subcommands()) {
    app = subs.front();
  }
  return *app;
}

/// CLI11's parse errors as one line: a missing value says so ("--seed: missing value").
std::string parse_error_text(const CLI::ParseError& e, const CLI::App& root) {
  std::string text = e.what();
  // ArgumentMismatch::TypedAtLeast: "--seed: 1 required N missing".
  const auto colon = text.find(": ");
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && colon != std::string::npos &&
      text.find(" required ") != std::string::npos && text.ends_with(" missing")) {
    text = text.substr(0, colon) + ": missing value";
  }
  return text + see_help(deepest_parsed(root));
}

/// Parses argv into root. Throws lf::InputError on bad usage: first for what the parse left over
/// along the commands given (an unknown option is named before a value it would have taken is
/// read as something else), then for a value's own problem. Help and version pass as CLI11
/// throws them.
void parse(CLI::App& root, int argc, const char* const* argv) {
  std::optional<InputError> value_error;
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) throw;  // CallForHelp, CallForVersion
    value_error = InputError(parse_error_text(e, root));
  } catch (const InputError& e) {
    value_error = e;
  }
  // A hidden command (rig calibrate) refuses everything itself.
  for (const CLI::App* app = &root; app && !app->get_group().empty();) {
    check_leftovers(*app);
    const auto subs = app->get_subcommands();
    app = subs.empty() ? nullptr : subs.front();
  }
  if (value_error) throw *value_error;
}

}  // namespace

void setup_root(CLI::App& root, HelpText help) {
  root.set_help_flag("-h,--help", "this help");
  root.formatter(std::make_shared<HelpFormatter>(std::move(help)));
  root.require_subcommand(0, 1);  // a command's argument named like a command is an argument
  root.allow_extras();            // refused by check_leftovers, in its words
}

CLI::App& add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                      HelpText help, const std::string& group) {
  CLI::App* sub = parent.add_subcommand(name, summary);
  sub->set_help_flag("-h,--help", "this help");
  sub->formatter(std::make_shared<HelpFormatter>(std::move(help)));
  sub->group(group);
  sub->allow_extras();
  sub->require_subcommand(0, 1);
  return *sub;
}

int run_selected(const CLI::App& parent, const std::vector<Command>& commands,
                 const std::function<int()>& none) {
  for (const Command& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  if (none) return none();
  std::vector<std::string> names;
  for (const CLI::App* c : visible_commands(parent)) names.push_back(c->get_name());
  const std::string path = command_path(parent);
  throw InputError((path.empty() ? "linefocus" : path) + ": missing command: " + join_names(names) +
                   see_help(parent));
}

int run_command_line(CLI::App& root, const std::vector<Command>& commands,
                     const std::function<int()>& none, int argc, const char* const* argv) {
  try {
    try {
      parse(root, argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << root.help();
      return 0;
    } catch (const CLI::CallForVersion& e) {
      std::cout << e.what() << "\n";
      return 0;
    }
    return run_selected(root, commands, none);
  } catch (const InputError& e) {
    std::cerr << "linefocus: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "linefocus: failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace lf::app
