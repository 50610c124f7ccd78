// Options read once (issue 36): each option is declared with what it reads, its range and
// the shape of its values, and its text is read into a typed value as the command line is
// parsed, so that no command body compares option strings or parses a length. The same
// declarations give --help, the man page and the completion their text, and build --from
// its allowlist of what a manifest may carry.
#pragma once

#include "core/error.hpp"
#include "parse.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geodome::cli {

/// What an option's value looks like, for the manifest's allowlist (build --from, issue 21).
enum class ValueShape { Flag, Number, Numbers, Length, Word, Fraction, Sheet, Text };

/// Whether `v` is 1 to 64 characters, each of `allowed`.
bool onlyOf(std::string_view v, std::string_view allowed);
/// Whether `value` has `shape`: the manifest's check of each value it carries.
bool hasShape(std::string_view value, ValueShape shape);

/// A number from `least` to `most`: else Error(InvalidInput), "WHAT must be a number from L
/// to M: got 'x'".
double readNumber(const std::string& text, const std::string& what, double least, double most);

/// The words of an enumerated option and what each means.
template <class T> using Words = std::vector<std::pair<std::string, T>>;

/// "a, b or c".
std::string wordList(const std::vector<std::string>& words);

/// One command's options, declared: each reads its text into its typed target as the
/// command line is parsed (a bad value is one line, Error(InvalidInput), before any work),
/// with the shape its values have. Options declared whereOrHow (an output, a program path,
/// a job count) are not the dome's: a manifest never carries them.
class Declarations {
  public:
    explicit Declarations(CLI::App* cmd) : cmd_(cmd) {}
    CLI::App* app() const { return cmd_; }

    /// A value read by `read` (which throws Error naming the option) into `to`; `fallback`,
    /// when not empty, is the default: read into `to` now, and shown in --help.
    template <class T>
    CLI::Option* value(const std::string& name, T& to, std::function<T(const std::string&)> read,
                       ValueShape shape, const std::string& help,
                       const std::string& fallback = "") {
        if (!fallback.empty()) {
            to = read(fallback);
        }
        CLI::Option* o = cmd_->add_option_function<std::string>(
            name, [&to, read](const std::string& text) { to = read(text); }, help);
        if (!fallback.empty()) {
            o->default_str(fallback);
        }
        return declare(o, shape);
    }
    /// A repeatable value, each read by `read`, in order; the texts kept in `texts`.
    template <class T>
    CLI::Option* values(const std::string& name, std::vector<T>& to,
                        std::function<T(const std::string&)> read, ValueShape shape,
                        const std::string& help) {
        CLI::Option* o = cmd_->add_option_function<std::vector<std::string>>(
            name,
            [&to, read](const std::vector<std::string>& texts) {
                to.clear();
                for (const std::string& t : texts) {
                    to.push_back(read(t));
                }
            },
            help);
        return declare(o, shape);
    }
    /// One of `words`: any other is "NAME must be a, b or c: got 'x'".
    template <class T>
    CLI::Option* choice(const std::string& name, T& to, Words<T> words, const std::string& help,
                        const std::string& fallback = "") {
        std::vector<std::string> names;
        for (const auto& w : words) {
            names.push_back(w.first);
        }
        std::string shown;
        for (const std::string& n : names) {
            shown += (shown.empty() ? "" : "|") + n;
        }
        return value<T>(
                   name, to,
                   [name, words, names](const std::string& text) {
                       for (const auto& [word, meaning] : words) {
                           if (text == word) {
                               return meaning;
                           }
                       }
                       throw Error(ErrorCode::InvalidInput,
                                   name + " must be " + wordList(names) + ": got '" + text + "'");
                   },
                   ValueShape::Word, help, fallback)
            ->option_text(shown);
    }
    /// A part's length (a bare number is millimetres) in `range`.
    CLI::Option* partLength(const std::string& name, Length& to, LengthRange range,
                            const std::string& help, const std::string& fallback = "");
    /// A dome-scale length (a bare number is in the output units) in `range`.
    CLI::Option* domeLength(const std::string& name, Length& to, LengthRange range,
                            const std::string& help, const std::string& fallback = "");
    /// A number from `least` to `most`: else "WHAT must be a number from L to M: got 'x'".
    CLI::Option* number(const std::string& name, double& to, double least, double most,
                        const std::string& help, const std::string& fallback,
                        const std::string& what = "");
    /// A plain value CLI11 reads (a whole number, a flag), declared with its shape.
    CLI::Option* plain(CLI::Option* o, ValueShape shape) { return declare(o, shape); }
    /// A where-or-how option: an output, a program, a job count, a file to read.
    CLI::Option* whereOrHow(CLI::Option* o);

    bool isWhereOrHow(const CLI::Option* o) const;
    /// The shape of the values a manifest may give `name`; none for an option it may not
    /// carry (a where-or-how option, or none of this command's).
    std::optional<ValueShape> manifestShape(std::string_view name) const;

  private:
    CLI::Option* declare(CLI::Option* o, ValueShape shape);

    CLI::App* cmd_;
    std::map<std::string, ValueShape, std::less<>> shapes_;
    std::set<const CLI::Option*> whereOrHow_;
};

} // namespace geodome::cli
