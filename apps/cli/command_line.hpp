#pragma once
/// The options of one `capkit` command, each declared once: its name, the name of its value (its
/// type: FILE, N, "x y z"), its help (with units and default), whether it is required. The usage
/// line, `capkit COMMAND --help` and the parsing all come from that declaration (CLI11 does the
/// parsing; it stays inside command_line.cpp).
///
/// Parsing keeps capkit's usage errors (UsageError): a value is checked by the option's own parser,
/// at its place on the command line, and a bad one names the option and what was expected; an
/// option without its value is "--model needs a value", an unknown one "unknown option '--bogus'",
/// a missing required one "--model is required" (or the message given to required()), one given
/// without what it needs or with what it excludes the message given to needs() or excludes().

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace capkit::cli {

class CommandLine {
 public:
  /// What option() and the others return, to say more about the option just declared.
  class Declared {
   public:
    /// The option must be given; `message` is the usage error without it (default "--name is required").
    Declared& required(const std::string& message = {});
    /// The option needs `other` (declared before it); `message` is the usage error without it. In the
    /// usage line an option that needs the one just before it is nested: "[--meshes DIR [--mesh-format F]]".
    Declared& needs(const std::string& other, const std::string& message);
    /// The option and `other` (declared before it) exclude each other; `message` is the usage error
    /// when both are given. In the usage line two neighbours that do: "[--posture NAME | --q ...]".
    Declared& excludes(const std::string& other, const std::string& message);

   private:
    friend class CommandLine;
    Declared(CommandLine& line, std::size_t index) : line_(&line), index_(index) {}
    CommandLine* line_;
    std::size_t index_;
  };

  /// `command` is the command's name (for the usage line).
  explicit CommandLine(std::string command);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// "--name VALUE": `parse(value)` is called at each occurrence, in command-line order; it throws
  /// UsageError for a bad value. `repeatable` marks an option that may be given more than once (in
  /// the usage line); another option given twice keeps what its last occurrence made of it.
  Declared option(const std::string& name, const std::string& value_name, const std::string& help,
                  std::function<void(const std::string&)> parse, bool repeatable = false);
  /// "--name VALUE", the value kept as it is.
  Declared text(const std::string& name, const std::string& value_name, const std::string& help, std::string& target);
  Declared path(const std::string& name, const std::string& value_name, const std::string& help,
                std::filesystem::path& target);
  /// "--name" alone: sets `target`.
  Declared flag(const std::string& name, const std::string& help, bool& target);
  /// The next argument that is not an option (`name` e.g. "OUT.csv" in the usage line).
  Declared positional(const std::string& name, const std::string& help, std::string& target);
  /// The (remaining) arguments that are not options, in order (`name` e.g. "DIR..." in the usage line).
  Declared positionals(const std::string& name, const std::string& help, std::vector<std::string>& target);

  /// Keeps `value` as long as the command line: the targets of a declaration made for its usage and
  /// help only (Command::options).
  template <class T>
  T& keep(T value) {
    auto kept = std::make_shared<T>(std::move(value));
    kept_.push_back(kept);
    return *kept;
  }

  /// Parses the arguments after the command's name. @throws UsageError as said above.
  void parse(const std::vector<std::string>& args);

  /// Whether the option `name` was given (after parse).
  [[nodiscard]] bool given(const std::string& name) const;

  /// The usage: the command and its options in declaration order, the optional ones in brackets:
  /// "plot SWEEP.csv --x COLUMN ... [--title TEXT]".
  [[nodiscard]] std::string usage() const;
  /// The options, one per line (wrapped), each with its value name and help; required ones say so.
  [[nodiscard]] std::string help() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::shared_ptr<void>> kept_;
};

}  // namespace capkit::cli
