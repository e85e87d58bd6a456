#include "cli/command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "cli/command.hpp"

namespace capkit::cli {

struct CommandLine::Impl {
  // An option another one needs or excludes, and the usage error when that rule is broken.
  struct Rule {
    std::size_t other;
    std::string message;
  };
  // What CLI11's option does not hold: the messages of its rules, whether it may be repeated.
  struct Entry {
    CLI::Option* option;  ///< its name, value name (type_name), help (description), required
    std::string missing;  ///< the usage error when a required option is missing
    bool repeatable = false;
    std::vector<Rule> needs, excludes;
  };
  std::string command;
  CLI::App app;
  std::vector<Entry> entries;

  explicit Impl(std::string name) : command(std::move(name)), app("", command) {
    app.set_help_flag();  // `capkit COMMAND --help` is answered before parsing (commands.cpp)
    app.allow_extras();   // unknown arguments are reported by parse(), before a missing required one
  }

  Declared add(CommandLine& line, CLI::Option* option, const std::string& value_name, bool repeatable) {
    option->type_name(value_name);
    entries.push_back({option, {}, repeatable, {}, {}});
    return Declared(line, entries.size() - 1);
  }

  static std::string name(const Entry& e) { return e.option->get_name(); }

  // The first argument that is no declared option (nor the value of one).
  void check_unknown() const {
    const std::vector<std::string> rest = app.remaining();
    if (!rest.empty()) throw UsageError("unknown option '" + rest.front() + "'");
  }

  // The first broken rule, in CLI11's order (option by option: required, needs, excludes).
  void check_rules() const {
    for (const Entry& e : entries) {
      if (e.option->get_required() && e.option->count() == 0)
        throw UsageError(e.missing.empty() ? name(e) + " is required" : e.missing);
      if (e.option->count() == 0) continue;
      for (const Rule& r : e.needs)
        if (entries[r.other].option->count() == 0) throw UsageError(r.message);
      for (const Rule& r : e.excludes)
        if (entries[r.other].option->count() > 0) throw UsageError(r.message);
    }
  }

  std::size_t index_of(const std::string& option) const {
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (name(entries[i]) == option) return i;
    throw std::logic_error("CommandLine: no option '" + option + "' declared before");
  }

  // "--name VALUE", or the name alone (a flag, a positional).
  static std::string item(const Entry& e) {
    const std::string value = e.option->get_type_name();
    return name(e) + (value.empty() ? "" : " " + value);
  }
};

CommandLine::Declared& CommandLine::Declared::required(const std::string& message) {
  Impl::Entry& entry = line_->impl_->entries[index_];
  entry.option->required();
  entry.missing = message;
  return *this;
}

CommandLine::Declared& CommandLine::Declared::needs(const std::string& other, const std::string& message) {
  Impl& impl = *line_->impl_;
  const std::size_t needed = impl.index_of(other);
  impl.entries[index_].option->needs(impl.entries[needed].option);
  impl.entries[index_].needs.push_back({needed, message});
  return *this;
}

CommandLine::Declared& CommandLine::Declared::excludes(const std::string& other, const std::string& message) {
  Impl& impl = *line_->impl_;
  const std::size_t excluded = impl.index_of(other);
  impl.entries[index_].option->excludes(impl.entries[excluded].option);  // CLI11 makes it mutual
  impl.entries[index_].excludes.push_back({excluded, message});
  impl.entries[excluded].excludes.push_back({index_, message});
  return *this;
}

CommandLine::CommandLine(std::string command) : impl_(std::make_unique<Impl>(std::move(command))) {}
CommandLine::~CommandLine() = default;

CommandLine::Declared CommandLine::option(const std::string& name, const std::string& value_name,
                                          const std::string& help, std::function<void(const std::string&)> parse,
                                          bool repeatable) {
  CLI::Option* option = impl_->app.add_option_function<std::string>(name, std::move(parse), help);
  option->trigger_on_parse();  // each occurrence parsed at its place, so the first bad value is the one reported
  return impl_->add(*this, option, value_name, repeatable);
}

CommandLine::Declared CommandLine::text(const std::string& name, const std::string& value_name,
                                        const std::string& help, std::string& target) {
  return option(name, value_name, help, [&target](const std::string& value) { target = value; });
}

CommandLine::Declared CommandLine::path(const std::string& name, const std::string& value_name,
                                        const std::string& help, std::filesystem::path& target) {
  return option(name, value_name, help, [&target](const std::string& value) { target = value; });
}

CommandLine::Declared CommandLine::flag(const std::string& name, const std::string& help, bool& target) {
  return impl_->add(*this, impl_->app.add_flag(name, target, help), "", false);
}

CommandLine::Declared CommandLine::positional(const std::string& name, const std::string& help,
                                              std::string& target) {
  return impl_->add(*this, impl_->app.add_option(name, target, help), "", false);
}

CommandLine::Declared CommandLine::positionals(const std::string& name, const std::string& help,
                                               std::vector<std::string>& target) {
  return impl_->add(*this, impl_->app.add_option(name, target, help), "", false);
}

void CommandLine::parse(const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    impl_->app.parse(reversed);
  } catch (const CLI::RequiredError&) {
    impl_->check_unknown();
    impl_->check_rules();
    throw;
  } catch (const CLI::RequiresError&) {
    impl_->check_unknown();
    impl_->check_rules();
    throw;
  } catch (const CLI::ExcludesError&) {
    impl_->check_unknown();
    impl_->check_rules();
    throw;
  } catch (const CLI::ArgumentMismatch& e) {
    // "--model: 1 required FILE missing": the last option has no value.
    const std::string what = e.what();
    if (what.find(" required ") != std::string::npos && what.find(" missing") != std::string::npos)
      throw UsageError(what.substr(0, what.find(':')) + " needs a value");
    throw UsageError(what);
  } catch (const CLI::ParseError& e) {
    impl_->check_unknown();
    throw UsageError(e.what());
  }
  impl_->check_unknown();
}

bool CommandLine::given(const std::string& name) const {
  for (const Impl::Entry& e : impl_->entries)
    if (Impl::name(e) == name) return e.option->count() > 0;
  return false;
}

std::string CommandLine::usage() const {
  const std::vector<Impl::Entry>& entries = impl_->entries;
  const auto with_previous = [&](const std::vector<Impl::Rule>& rules, std::size_t i) {
    return std::any_of(rules.begin(), rules.end(), [&](const Impl::Rule& r) { return r.other + 1 == i; });
  };
  std::string s = impl_->command;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Impl::Entry& e = entries[i];
    std::string item = Impl::item(e);
    // An optional neighbour that excludes this one, or needs it, goes in its brackets.
    if (!e.option->get_required() && i + 1 < entries.size() && !entries[i + 1].option->get_required()) {
      const Impl::Entry& next = entries[i + 1];
      if (with_previous(next.excludes, i + 1)) {
        s += " [" + item + " | " + Impl::item(next) + "]";
        ++i;
        continue;
      }
      if (with_previous(next.needs, i + 1)) {
        s += " [" + item + " [" + Impl::item(next) + "]]";
        ++i;
        continue;
      }
    }
    s += " " + (e.option->get_required() ? item : "[" + item + "]") + (e.repeatable ? "..." : "");
  }
  return s;
}

std::string CommandLine::help() const {
  constexpr std::size_t kWidth = 100, kMaxColumn = 30;
  const auto left = [](const Impl::Entry& e) { return "  " + Impl::item(e); };
  std::size_t column = 0;
  for (const Impl::Entry& e : impl_->entries)
    if (left(e).size() + 2 <= kMaxColumn) column = std::max(column, left(e).size() + 2);
  std::ostringstream out;
  for (const Impl::Entry& e : impl_->entries) {
    std::string line = left(e);
    if (line.size() + 2 > column) {
      out << line << "\n";
      line.clear();
    }
    line.resize(column, ' ');
    std::istringstream words(e.option->get_description() + (e.option->get_required() ? "; required" : "") +
                             (e.repeatable ? " (repeatable)" : ""));
    bool first = true;
    for (std::string word; words >> word; first = false) {
      if (!first && line.size() + 1 + word.size() > kWidth) {
        out << line << "\n";
        line.assign(column, ' ');
        first = true;
      }
      line += (first ? "" : " ") + word;
    }
    out << line << "\n";
  }
  return out.str();
}

}  // namespace capkit::cli
