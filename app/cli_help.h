#pragma once
// How every `linefocus ... --help` is laid out (a CLI11 formatter): one or two example command
// lines first, then the usage lines, the command's prose, each argument and option with the name
// of its value, what it does and its default, the commands under it, and the closing prose.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace lf::app {

/// A command's help beyond what its options say of themselves.
struct HelpText {
  std::vector<std::string> examples;  ///< whole command lines, "linefocus scan ...  # what for"
  std::vector<std::string> usage;     ///< "linefocus scan [SCENE.yaml] [options]", one per form
  std::string synopsis;               ///< the parent's list shows this, e.g. "scan [SCENE.yaml]"
  std::string about;                  ///< paragraphs between the usage and the options
  std::string footer;                 ///< paragraphs after the options
  /// The commands under it listed with their options (rig), not one line each.
  bool expand_commands = false;
};

/// The formatter of one app: its HelpText and the options CLI11 knows.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(HelpText text) : text_(std::move(text)) {}
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override;
  const HelpText& text() const { return text_; }

 private:
  HelpText text_;
};

/// The HelpText of an app whose formatter is a HelpFormatter, else nullptr.
const HelpText* help_text(const CLI::App& app);

}  // namespace lf::app
