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

namespace {

// Each command: its synopsis and description, and each option with its value, default
// and whether it is required.
std::string manCommands(const CLI::App& app) {
    std::string s;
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
    return s;
}

// EXIT STATUS and ENVIRONMENT.
std::string manExitAndEnvironment() {
    std::string s;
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
    s += ".SH ENVIRONMENT\n";
    s += ".TP\n.B PATH\nwhere \\fBopenscad\\fR (unless \\-\\-openscad names one), "
         "\\fBprusa\\-slicer\\fR (for \\-\\-slice) and \\fBbwrap\\fR (bubblewrap, which confines "
         "both to the build folder) are found. Each child program runs with a clean "
         "environment: a system PATH, HOME=/tmp and LC_ALL=C.UTF-8, nothing else.\n";
    s += ".TP\n.B DISPLAY\nnot needed: geodome renders STL without one. A picture with "
         "\\fBopenscad \\-o hub.png\\fR needs one; on a machine without a display run it "
         "under \\fBxvfb\\-run \\-a\\fR.\n";
    return s;
}

// FILES: what a build folder holds.
std::string manFiles() {
    std::string s;
    s += ".SH FILES\nA build folder (\\fBgeodome build \\-o DIR\\fR) holds:\n";
    const char* files[][2] = {
        {"geodome.json", "the manifest: the command, every option and each file's SHA-256; "
                         "build \\-\\-from DIR/geodome.json rebuilds from it, and render and a "
                         "rebuild refuse a folder whose files were edited or added"},
        {"cutlist.json", "the cut list (schema geodome.cutlist/1)"},
        {"geodome.scad, dome_data.scad", "the OpenSCAD library and the dome's numbers"},
        {"hub_H*.scad, strut_*.scad, panel_P*.scad, frame.scad, shell.scad",
         "one file per part; with \\-\\-stl (or geodome render), each rendered to a checked "
         ".stl beside it"},
        {"parts.csv", "every part, its count and its file"},
        {"bom.csv", "the bill of materials: stock, struts, hubs, bolts with their length, nuts "
                    "and washers with 10% spare, anchors, panels and sheets, and the filament once "
                    "every part is rendered; costed with "
                    "\\-\\-prices"},
        {"print-list.csv, print-list.js", "with STLs: what to print, each part's size, "
                                          "filament and mass, and the parts too large for "
                                          "\\-\\-bed"},
        {"plate-N.gcode", "with \\-\\-slice: each plate's G-code, the hubs on a full bed"},
        {"schematic.svg", "the assembly map seen from above"},
        {"panels-N.svg", "laser-cut panel sheets of \\-\\-sheet"},
        {"plates-N.svg, plate_H*.scad", "with \\-\\-hub\\-style flat\\-plate: both flat "
                                        "plates of every hub to cut, with their bolt and screw "
                                        "holes, and each plate extruded"},
        {"net-N.svg, net.pdf", "the foldable net's sheets, with glue tabs (\\-\\-net); "
                               "net.pdf has them all, a page each at true size: print it at "
                               "100%"},
        {"footing.svg, footing.csv", "the anchor plan of the ground hubs, and each anchor's "
                                     "position and, with \\-\\-load, what it must hold"},
        {"analysis.json, forces.svg", "with \\-\\-load, the structural check"},
        {"*.dxf", "each drawing above as DXF (AutoCAD 2000, mm): layers CUT red, SCORE blue, "
                  "LABEL black, the same outlines as the SVG"},
        {"index.html, report.js, three.min.js, OrbitControls.js",
         "the report page: open index.html in a browser (works offline)"},
        {"dome.glb", "the dome as a glTF 2.0 model, for a viewer or a game engine"}};
    for (const auto& [name, what] : files) {
        s += fmt::format(".TP\n.B {}\n{}\n", roff(name), what);
    }
    return s;
}

// EXAMPLES.
std::string manExamples() {
    std::string s;
    s += ".SH EXAMPLES\n";
    const char* examples[][2] = {
        {"geodome paper gd 5 2 \\-\\-radius 120mm \\-\\-sheet Letter \\-o lamp",
         "A paper model: the net alone, with glue tabs, as net.pdf to print at 100% and its "
         "sheets as SVG and DXF."},
        {"geodome build gd 2 0 \\-\\-cut 1/2 \\-\\-hub\\-style flat\\-plate "
         "\\-\\-strut\\-section rect:38x89 \\-o timber",
         "A timber dome of 2x4s on edge between plywood hub plates: the plates to cut "
         "(plates-N.svg and .dxf), each strut's seat and where to drill it."},
        {"geodome build gd 3 0 \\-\\-cut 5/8 \\-\\-radius 2m \\-o dome \\-\\-stl",
         "A 3V 5/8 dome of radius 2 m: its OpenSCAD project, cut list, assembly map and "
         "printable hubs in dome/."},
        {"geodome info gd 3 0 \\-\\-cut 5/8 \\-\\-radius 6ft6in \\-\\-units in",
         "The cut list as tables in inches, to 1/16. Lengths are typed as 2.5m, 2500mm, 8ft, "
         "6'6\\(dq (quoted), 6ft6in or 1 1/2in; units in any letter case."},
        {"geodome build gd 4 0 \\-\\-cut 1/2 \\-\\-radius 3m \\-\\-riser 0.8m \\-\\-door 1.9m "
         "\\-o shelter",
         "A walk-in dome: a riser wall and a door."},
        {"geodome analyze gd 3 0 \\-\\-cut 5/8 \\-\\-radius 3m \\-\\-section emt\\-1 "
         "\\-\\-material steel \\-\\-load self \\-\\-load snow=1kPa",
         "Whether the frame stands: forces, deflection, buckling and what each anchor holds."},
        {"geodome build gp 2 1 \\-\\-radius 100mm \\-\\-strut\\-diameter 2mm \\-\\-sheet A4 "
         "\\-\\-tabs \\-o lamp",
         "A Goldberg lamp: panel sheets and a glueable net on A4."},
        {"geodome export gd 8 3 \\-\\-format obj > gd83.obj", "The polyhedron as a mesh."}};
    for (const auto& [command, what] : examples) {
        s += fmt::format(".TP\n.B {}\n{}\n", command, what);
    }
    return s;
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
    s += manCommands(app) + manExitAndEnvironment() + manFiles() + manExamples();
    s += ".SH \"SEE ALSO\"\n.BR openscad (1),\n.BR prusa\\-slicer (1),\n.BR bwrap (1)\n";
    return s;
}

std::string bashCompletion(const CLI::App& app) {
    // Per command: every option at every position; after an option that takes a value, its
    // fixed values (--up vertex|face|edge), a file or folder where it names one, and nothing
    // for free text (--cut 5/8: file names would only mislead).
    std::string commands, cases;
    for (const CLI::App* cmd : app.get_subcommands({})) {
        commands += (commands.empty() ? "" : " ") + cmd->get_name();
        std::string options, values, free;
        bool takesKind = false;
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_positional()) {
                takesKind = takesKind || o->get_name() == "kind";
                continue;
            }
            std::string pattern;
            for (const std::string& l : o->get_lnames()) {
                options += " --" + l;
                pattern += (pattern.empty() ? "--" : "|--") + l;
            }
            for (const std::string& sn : o->get_snames()) {
                options += " -" + sn;
                pattern += (pattern.empty() ? "-" : "|-") + sn;
            }
            if (o->get_items_expected_max() == 0 || pattern.empty()) {
                continue; // a flag
            }
            const std::vector<std::string> fixed = fixedValues(o);
            const std::string name = o->get_name(false, true);
            if (!fixed.empty()) {
                std::string words;
                for (const std::string& v : fixed) {
                    words += (words.empty() ? "" : " ") + v;
                }
                values += fmt::format("                {}) COMPREPLY=($(compgen -W \"{}\" -- "
                                      "\"$cur\")); return ;;\n",
                                      pattern, words);
            } else if (name.find("--output") != std::string::npos) {
                values += fmt::format("                {}) COMPREPLY=($(compgen -d -- "
                                      "\"$cur\")); return ;;\n",
                                      pattern);
            } else if (name.find("--from") != std::string::npos ||
                       name.find("--openscad") != std::string::npos ||
                       name.find("--prices") != std::string::npos) {
                values += fmt::format("                {}) COMPREPLY=($(compgen -f -- "
                                      "\"$cur\")); return ;;\n",
                                      pattern);
            } else {
                free += (free.empty() ? "" : "|") + pattern;
            }
        }
        if (!free.empty()) {
            values += fmt::format("                {}) COMPREPLY=(); return ;;\n", free);
        }
        const std::string first = takesKind ? "gd gp" : cmd->get_name() == "render" ? "DIR" : "";
        cases += fmt::format("        {})\n            case \"$prev\" in\n{}            esac\n"
                             "            first=\"{}\"\n            opts=\"{}\" ;;\n",
                             cmd->get_name(), values, first, options.substr(1));
    }
    return fmt::format(R"(# bash completion for geodome, written by geodome --help-bash-completion.
_geodome() {{
    local cur prev command opts first
    cur="${{COMP_WORDS[COMP_CWORD]}}"
    prev="${{COMP_WORDS[COMP_CWORD-1]}}"
    if [ "$COMP_CWORD" -eq 1 ]; then
        COMPREPLY=($(compgen -W "{} --help --version" -- "$cur"))
        return
    fi
    command="${{COMP_WORDS[1]}}"
    case "$command" in
{}        *) return ;;
    esac
    if [[ "$cur" == -* ]]; then
        COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    elif [ "$COMP_CWORD" -eq 2 ] && [ "$first" = DIR ]; then
        COMPREPLY=($(compgen -d -- "$cur"))
    elif [ "$COMP_CWORD" -eq 2 ] && [ -n "$first" ]; then
        COMPREPLY=($(compgen -W "$first $opts" -- "$cur"))
    else
        COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    fi
}}
complete -F _geodome geodome
)",
                       commands, cases);
}

} // namespace geodome::cli
