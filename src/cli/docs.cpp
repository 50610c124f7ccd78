// The man page and the bash completion, written from the same CLI11 definitions as --help,
// so that neither drifts from the program. The build runs `geodome --help-man` and
// `geodome --help-bash-completion` to make them.
#include "docs.hpp"

#include <cctype>
#include <fmt/format.h>
#include <sstream>
#include <vector>

namespace geodome::cli {
namespace {

// Text for roff: backslashes and hyphens escaped, no line starting with a control character.
std::string roff(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') {
            out += "\\e";
        } else if (c == '-') {
            out += "\\-";
        } else {
            out += c;
        }
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) {
        out = "\\&" + out;
    }
    return out;
}

std::vector<std::string> fixedValues(const CLI::Option* o) {
    std::vector<std::string> values;
    const std::string text = o->get_option_text();
    if (text.find('|') == std::string::npos) {
        return values;
    }
    std::stringstream ss(text);
    for (std::string v; std::getline(ss, v, '|');) {
        if (v.find_first_of(".=:,") == std::string::npos) { // a form, not a value
            values.push_back(v);
        }
    }
    return values;
}

std::string optionNames(const CLI::Option* o) {
    std::string names;
    for (const std::string& s : o->get_snames()) {
        names += (names.empty() ? "-" : ", -") + s;
    }
    for (const std::string& l : o->get_lnames()) {
        names += (names.empty() ? "--" : ", --") + l;
    }
    return names;
}

std::string valueName(const CLI::Option* o) {
    if (o->get_items_expected_max() == 0) {
        return "";
    }
    const std::string text = o->get_option_text();
    return text.empty() ? "VALUE" : text;
}

} // namespace

std::string manPage(const CLI::App& app, const std::string& version) {
    std::string s;
    s += fmt::format(".TH GEODOME 1 \"\" \"geodome {}\" \"User Commands\"\n", version);
    s += ".SH NAME\ngeodome \\- geodesic domes and Goldberg polyhedra, GD(m,n) and GP(m,n), for "
         "makers\n";
    s += ".SH SYNOPSIS\n.B geodome\n\\fICOMMAND\\fR [\\fIARGUMENTS\\fR] [\\fIOPTIONS\\fR]\n";
    s += ".SH DESCRIPTION\ngeodome builds the geodesic polyhedron GD(m,n) of any class, or its "
         "dual, the Goldberg polyhedron GP(m,n), exactly, cuts a dome from it, and writes what "
         "a builder needs. Every output (cut list, tables, OpenSCAD parts, SVG sheets, nets, "
         "anchor plan, structural check, mesh export) describes the same dome.\n";
    s += ".SH COMMANDS\n";
    for (const CLI::App* cmd : app.get_subcommands({})) {
        std::string synopsis = "geodome " + cmd->get_name();
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_positional()) {
                std::string name = o->get_name();
                for (char& c : name) {
                    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                }
                synopsis += " " + name;
            }
        }
        s +=
            fmt::format(".SS \"{} [options]\"\n{}\n", roff(synopsis), roff(cmd->get_description()));
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_name() == "--help" || o->get_name() == "-h,--help") {
                continue;
            }
            std::string head = o->get_positional() ? o->get_name() : optionNames(o);
            const std::string value = o->get_positional() ? "" : valueName(o);
            s += ".TP\n.B " + roff(head) + (value.empty() ? "" : " \\fI" + roff(value) + "\\fR") +
                 "\n" + roff(o->get_description());
            const std::string def = o->get_default_str();
            if (!def.empty() && o->get_items_expected_max() != 0) {
                s += " (default: " + roff(def) + ")";
            }
            if (o->get_required()) {
                s += " (required)";
            }
            s += "\n";
        }
    }
    s += ".SH \"EXIT STATUS\"\n";
    const char* codes[][2] = {{"0", "done"},
                              {"1", "an internal error"},
                              {"2", "bad input or usage: one line on standard error says which"},
                              {"3", "too large to make"},
                              {"4", "an output could not be written (a full disk too, standard "
                                    "output included)"},
                              {"5", "openscad, prusa-slicer or the sandbox missing, or a render "
                                    "failed"},
                              {"6", "analyze: the frame is a mechanism under these joints"},
                              {"7", "the build folder is in use by another geodome (see --wait)"},
                              {"128+N", "stopped by signal N (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP, "
                                        "141 SIGPIPE, 131 SIGQUIT)"}};
    for (const auto& [code, meaning] : codes) {
        s += fmt::format(".TP\n.B {}\n{}\n", code, roff(meaning));
    }
    s += ".SH FILES\nA build folder (\\fBgeodome build \\-o DIR\\fR) holds:\n";
    const char* files[][2] = {
        {"geodome.json", "the manifest: the command, every option and each file's SHA-256; "
                         "build \\-\\-from DIR/geodome.json rebuilds from it"},
        {"cutlist.json", "the cut list (schema geodome.cutlist/1)"},
        {"geodome.scad, dome_data.scad", "the OpenSCAD library and the dome's numbers"},
        {"hub_H*.scad, strut_*.scad, panel_P*.scad, frame.scad, shell.scad",
         "one file per part; with \\-\\-stl, each rendered to a checked .stl"},
        {"parts.csv, print-list.csv", "the parts and what to print"},
        {"schematic.svg", "the assembly map seen from above"},
        {"panels-N.svg, net-N.svg", "laser-cut panel sheets and foldable nets"},
        {"footing.svg, footing.csv", "the anchor plan of the ground hubs"},
        {"analysis.json, forces.svg", "with \\-\\-load, the structural check"}};
    for (const auto& [name, what] : files) {
        s += fmt::format(".TP\n.B {}\n{}\n", roff(name), what);
    }
    s += ".SH \"SEE ALSO\"\n.BR openscad (1)\n";
    return s;
}

std::string bashCompletion(const CLI::App& app) {
    std::string commands, cases;
    for (const CLI::App* cmd : app.get_subcommands({})) {
        commands += (commands.empty() ? "" : " ") + cmd->get_name();
        std::string options, values;
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_positional()) {
                continue;
            }
            for (const std::string& l : o->get_lnames()) {
                options += " --" + l;
            }
            for (const std::string& sn : o->get_snames()) {
                options += " -" + sn;
            }
            const std::vector<std::string> fixed = fixedValues(o);
            if (!fixed.empty()) {
                std::string words;
                for (const std::string& v : fixed) {
                    words += (words.empty() ? "" : " ") + v;
                }
                std::string pattern;
                for (const std::string& l : o->get_lnames()) {
                    pattern += (pattern.empty() ? "--" : "|--") + l;
                }
                values += fmt::format("                {}) COMPREPLY=($(compgen -W \"{}\" -- "
                                      "\"$cur\")); return ;;\n",
                                      pattern, words);
            }
        }
        cases += fmt::format("        {})\n            case \"$prev\" in\n{}            esac\n"
                             "            opts=\"{}\" ;;\n",
                             cmd->get_name(), values, options.substr(1));
    }
    return fmt::format(R"(# bash completion for geodome, written by geodome --help-bash-completion.
_geodome() {{
    local cur prev command opts
    cur="${{COMP_WORDS[COMP_CWORD]}}"
    prev="${{COMP_WORDS[COMP_CWORD-1]}}"
    if [ "$COMP_CWORD" -eq 1 ]; then
        COMPREPLY=($(compgen -W "{} --help --version" -- "$cur"))
        return
    fi
    command="${{COMP_WORDS[1]}}"
    if [ "$COMP_CWORD" -eq 2 ] && [ "$command" != render ]; then
        COMPREPLY=($(compgen -W "gd gp" -- "$cur"))
        return
    fi
    case "$command" in
{}        *) return ;;
    esac
    if [[ "$cur" == -* ]]; then
        COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    else
        COMPREPLY=($(compgen -f -- "$cur"))
    fi
}}
complete -F _geodome geodome
)",
                       commands, cases);
}

} // namespace geodome::cli
