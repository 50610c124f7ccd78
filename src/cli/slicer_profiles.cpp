// PrusaSlicer's vendor bundles: their presets resolved and flattened, and the compatibility
// conditions that pick a printer's print and filament presets (see slicer_profiles.hpp).
#include "cli/slicer_profiles.hpp"

#include "cli/child.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace geodome::cli {

namespace fs = std::filesystem;

namespace {

using Config = std::map<std::string, std::string>;

// One bundle: its vendor's name and its sections, "printer:NAME" -> keys, in file order.
struct Bundle {
    std::string vendor;
    std::map<std::string, Config> sections;
    std::vector<std::string> order;
};

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    const auto b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

Bundle readBundle(const fs::path& file) {
    Bundle b;
    std::ifstream in(file);
    std::string line, section;
    while (std::getline(in, line)) {
        line = trim(line);
        if (line.empty() || line[0] == '#' || line[0] == ';') {
            continue;
        }
        if (line.front() == '[' && line.back() == ']') {
            section = line.substr(1, line.size() - 2);
            if (!b.sections.count(section)) {
                b.order.push_back(section);
            }
            b.sections[section];
            continue;
        }
        const auto eq = line.find('=');
        if (eq != std::string::npos && !section.empty()) {
            b.sections[section][trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
        }
    }
    b.vendor =
        b.sections["vendor"].count("name") ? b.sections["vendor"]["name"] : file.stem().string();
    return b;
}

// Every bundle in dir; ToolError when there is none (prusa-slicer is not installed).
std::vector<Bundle> readBundles(const std::string& dir) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".ini" && e.is_regular_file(ec)) {
            files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        throw ToolError("--printer needs PrusaSlicer's vendor bundles in " + dir +
                        ": install prusa-slicer (apt-get install prusa-slicer, or tools/setup)");
    }
    std::vector<Bundle> out;
    for (const fs::path& f : files) {
        out.push_back(readBundle(f));
    }
    return out;
}

// A preset with its parents' keys under its own: `inherits = A; B` applies A, then B, then
// the preset itself, each parent resolved the same way.
Config resolve(const Bundle& b, const std::string& kind, const std::string& name, int depth = 0) {
    const auto it = b.sections.find(kind + ":" + name);
    if (it == b.sections.end() || depth > 32) {
        return {};
    }
    Config out;
    if (const auto parents = it->second.find("inherits"); parents != it->second.end()) {
        std::istringstream list(parents->second);
        for (std::string p; std::getline(list, p, ';');) {
            if (!trim(p).empty()) {
                for (const auto& [k, v] : resolve(b, kind, trim(p), depth + 1)) {
                    out[k] = v;
                }
            }
        }
    }
    for (const auto& [k, v] : it->second) {
        out[k] = v;
    }
    out.erase("inherits");
    return out;
}

bool concrete(const std::string& name) {
    return name.find('*') == std::string::npos;
}

// The presets of a kind in a bundle a maker can pick, in file order.
std::vector<std::string> presets(const Bundle& b, const std::string& kind) {
    std::vector<std::string> out;
    for (const std::string& s : b.order) {
        if (s.rfind(kind + ":", 0) == 0 && concrete(s.substr(kind.size() + 1))) {
            out.push_back(s.substr(kind.size() + 1));
        }
    }
    return out;
}

// A config value as a number: its i-th of a comma-separated vector, "15%" as 15.
std::optional<double> number(const std::string& value, std::size_t i = 0) {
    std::istringstream list(value);
    std::string item;
    for (std::size_t k = 0; k <= i; ++k) {
        if (!std::getline(list, item, ',')) {
            return std::nullopt;
        }
    }
    item = trim(item);
    if (!item.empty() && item.back() == '%') {
        item.pop_back();
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::string unquoted(const std::string& v) {
    return v.size() >= 2 && v.front() == '"' && v.back() == '"' ? v.substr(1, v.size() - 2) : v;
}

// ---- the condition language ------------------------------------------------------------

struct Token {
    enum Kind { Name, Number, Text, Regex, Op, End } kind = End;
    std::string text;
};

std::vector<Token> tokens(const std::string& s) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::size_t j = i;
            while (j < s.size() &&
                   (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) {
                ++j;
            }
            if (j < s.size() && s[j] == '[') {
                j = s.find(']', j);
                if (j == std::string::npos) {
                    throw std::invalid_argument("an unclosed [");
                }
                ++j;
            }
            out.push_back({Token::Name, s.substr(i, j - i)});
            i = j;
        } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
                   (c == '-' && i + 1 < s.size() &&
                    std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            std::size_t j = i + 1;
            while (j < s.size() &&
                   (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) {
                ++j;
            }
            out.push_back({Token::Number, s.substr(i, j - i)});
            i = j;
        } else if (c == '"' || c == '/') {
            const std::size_t j = s.find(c, i + 1);
            if (j == std::string::npos) {
                throw std::invalid_argument("an unclosed string or regular expression");
            }
            out.push_back({c == '"' ? Token::Text : Token::Regex, s.substr(i + 1, j - i - 1)});
            i = j + 1;
        } else {
            static const char* ops[] = {"==", "!=", "<=", ">=", "=~", "!~",
                                        "<",  ">",  "!",  "(",  ")"};
            bool found = false;
            for (const char* op : ops) {
                if (s.compare(i, std::char_traits<char>::length(op), op) == 0) {
                    out.push_back({Token::Op, op});
                    i += std::char_traits<char>::length(op);
                    found = true;
                    break;
                }
            }
            if (!found) {
                throw std::invalid_argument(std::string("an unknown character ") + c);
            }
        }
    }
    out.push_back({});
    return out;
}

// A recursive descent over the tokens: or, and, not, comparison.
class Condition {
  public:
    Condition(const std::string& text, const Config& config) : t_(tokens(text)), config_(config) {}
    bool holds() {
        const bool v = orExpr();
        if (t_[at_].kind != Token::End) {
            throw std::invalid_argument("text after the end");
        }
        return v;
    }

  private:
    bool word(const char* w) const { return t_[at_].kind == Token::Name && t_[at_].text == w; }
    bool op(const char* o) const { return t_[at_].kind == Token::Op && t_[at_].text == o; }
    bool orExpr() {
        bool v = andExpr();
        while (word("or")) {
            ++at_;
            v = andExpr() || v;
        }
        return v;
    }
    bool andExpr() {
        bool v = unary();
        while (word("and")) {
            ++at_;
            v = unary() && v;
        }
        return v;
    }
    bool unary() {
        if (op("!") || word("not")) {
            ++at_;
            return !unary();
        }
        if (op("(")) {
            ++at_;
            const bool v = orExpr();
            if (!op(")")) {
                throw std::invalid_argument("an unclosed (");
            }
            ++at_;
            return v;
        }
        return comparison();
    }
    // A key's value: "nozzle_diameter[0]" the first of its values.
    std::string valueOf(const std::string& name) const {
        const auto bracket = name.find('[');
        const std::string key = name.substr(0, bracket);
        const auto it = config_.find(key);
        if (it == config_.end()) {
            throw std::invalid_argument("an unknown key " + key);
        }
        if (bracket == std::string::npos) {
            return unquoted(it->second);
        }
        const auto i = static_cast<std::size_t>(std::stoul(name.substr(bracket + 1)));
        std::istringstream list(it->second);
        std::string item;
        for (std::size_t k = 0; k <= i; ++k) {
            if (!std::getline(list, item, ',')) {
                throw std::invalid_argument("no value " + std::to_string(i) + " of " + key);
            }
        }
        return unquoted(trim(item));
    }
    bool comparison() {
        const Token left = t_[at_++];
        if (left.kind != Token::Name && left.kind != Token::Number && left.kind != Token::Text) {
            throw std::invalid_argument("a value expected");
        }
        const std::string a = left.kind == Token::Name ? valueOf(left.text) : left.text;
        if (t_[at_].kind != Token::Op || op("(") || op(")") || op("!")) {
            // A bare key: a boolean.
            const auto n = number(a);
            return n ? *n != 0 : a == "true";
        }
        const std::string o = t_[at_++].text;
        const Token right = t_[at_++];
        if (o == "=~" || o == "!~") {
            if (right.kind != Token::Regex) {
                throw std::invalid_argument("a /regular expression/ expected");
            }
            const bool m = std::regex_match(a, std::regex(right.text));
            return o == "=~" ? m : !m;
        }
        const std::string b = right.kind == Token::Name ? valueOf(right.text) : right.text;
        const auto x = number(a), y = number(b);
        if (x && y) {
            return o == "=="   ? *x == *y
                   : o == "!=" ? *x != *y
                   : o == "<"  ? *x < *y
                   : o == ">"  ? *x > *y
                   : o == "<=" ? *x <= *y
                               : *x >= *y;
        }
        return o == "=="   ? a == b
               : o == "!=" ? a != b
               : o == "<"  ? a < b
               : o == ">"  ? a > b
               : o == "<=" ? a <= b
                           : a >= b;
    }

    std::vector<Token> t_;
    const Config& config_;
    std::size_t at_ = 0;
};

// Whether a print or filament preset is offered for the printer: listed in its
// compatible_printers, or its condition holding for the printer (and, for a filament, its
// compatible_prints_condition for the print); with neither, for every printer.
bool offered(const Config& preset, const std::string& printerName, const Config& printer,
             const Config* print = nullptr) {
    const auto list = preset.find("compatible_printers");
    if (list != preset.end() && !trim(list->second).empty()) {
        // "A"; "B" (quoted names, ;-separated)
        return list->second.find("\"" + printerName + "\"") != std::string::npos ||
               trim(list->second) == printerName;
    }
    const auto cond = preset.find("compatible_printers_condition");
    if (cond != preset.end() && !trim(cond->second).empty() &&
        !conditionHolds(unquoted(cond->second), printer)) {
        return false;
    }
    const auto prints = preset.find("compatible_prints_condition");
    if (print && prints != preset.end() && !trim(prints->second).empty() &&
        !conditionHolds(unquoted(prints->second), *print)) {
        return false;
    }
    return true;
}

} // namespace

bool conditionHolds(const std::string& condition, const Config& config) {
    try {
        return Condition(condition, config).holds();
    } catch (const std::exception&) {
        return false; // not a condition we read: offered for nothing
    }
}

std::vector<std::pair<std::string, std::string>> slicerPrinters(const std::string& dir) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Bundle& b : readBundles(dir)) {
        for (const std::string& p : presets(b, "printer")) {
            const Config c = resolve(b, "printer", p);
            const auto tech = c.find("printer_technology");
            if (tech == c.end() || tech->second == "FFF") {
                out.emplace_back(b.vendor, p);
            }
        }
    }
    return out;
}

std::string SlicerProfile::name() const {
    return fmt::format("{} / {} / {} ({})", printer, print, filament, vendor);
}

std::string SlicerProfile::ini() const {
    std::string out = fmt::format("# {}: PrusaSlicer's presets, flattened by geodome\n", name());
    for (const auto& [k, v] : config) {
        out += k + " = " + v + "\n";
    }
    return out;
}

namespace {

// The bed's width and depth from bed_shape ("0x0,250x0,250x210,0x210"), mm.
std::pair<double, double> bedOf(const std::string& shape) {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    std::istringstream list(shape);
    for (std::string point; std::getline(list, point, ',');) {
        const auto x = point.find('x');
        if (x == std::string::npos) {
            continue;
        }
        const auto px = number(point.substr(0, x)), py = number(point.substr(x + 1));
        if (px && py) {
            x0 = std::min(x0, *px), x1 = std::max(x1, *px);
            y0 = std::min(y0, *py), y1 = std::max(y1, *py);
        }
    }
    return x1 > x0 && y1 > y0 ? std::pair(x1 - x0, y1 - y0) : std::pair(0.0, 0.0);
}

// What estimateFilament needs, from the flattened presets.
PrintProfile estimateOf(const Config& config, double layerHeight) {
    const auto key = [&](const char* k) {
        const auto it = config.find(k);
        return it == config.end() ? std::optional<double>() : number(it->second);
    };
    PrintProfile e;
    e.layerHeight = layerHeight;
    e.nozzle = key("nozzle_diameter").value_or(e.nozzle);
    e.filamentDiameter = key("filament_diameter").value_or(e.filamentDiameter);
    e.perimeters = static_cast<int>(key("perimeters").value_or(e.perimeters));
    e.topLayers = static_cast<int>(key("top_solid_layers").value_or(e.topLayers));
    e.bottomLayers = static_cast<int>(key("bottom_solid_layers").value_or(e.bottomLayers));
    e.infill = key("fill_density").value_or(100 * e.infill) / 100;
    // An extrusion width is mm, or a percentage of the layer height; 0 passes it on (a
    // perimeter's to extrusion_width, and that one to PrusaSlicer's own 1.125 nozzles).
    for (const char* k : {"perimeter_extrusion_width", "extrusion_width"}) {
        const auto it = config.find(k);
        const std::optional<double> w = it == config.end() ? std::nullopt : number(it->second);
        if (w && *w > 0) {
            e.perimeterWidth = it->second.ends_with('%') ? *w / 100 * layerHeight : *w;
            break;
        }
    }
    return e;
}

std::string listing(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        out += (i ? "; " : "") + names[i];
    }
    return out;
}

} // namespace

SlicerProfile slicerProfile(const std::string& dir, const std::string& printer, double layerHeight,
                            const std::string& filament) {
    const std::vector<Bundle> bundles = readBundles(dir);
    const Bundle* bundle = nullptr;
    for (const Bundle& b : bundles) {
        const auto p = presets(b, "printer");
        if (std::find(p.begin(), p.end(), printer) != p.end()) {
            bundle = &b;
            break;
        }
    }
    if (!bundle) {
        throw Error(ErrorCode::InvalidInput,
                    "--printer '" + printer + "' is not a printer of PrusaSlicer's bundles in " +
                        dir + ": `geodome build ... --printer list` lists them");
    }
    SlicerProfile out;
    out.vendor = bundle->vendor;
    out.printer = printer;
    Config printerConfig = resolve(*bundle, "printer", printer);
    // num_extruders: not a key, but the conditions use it (one nozzle_diameter each).
    printerConfig["num_extruders"] =
        std::to_string(std::count(printerConfig["nozzle_diameter"].begin(),
                                  printerConfig["nozzle_diameter"].end(), ',') +
                       1);
    // The print preset of the layer height that PrusaSlicer offers for the printer: its
    // default one if that is of the height, else the first of the height in the bundle.
    std::vector<std::string> ofHeight, heights;
    for (const std::string& p : presets(*bundle, "print")) {
        const Config c = resolve(*bundle, "print", p);
        if (!offered(c, printer, printerConfig)) {
            continue;
        }
        const auto h = c.count("layer_height") ? number(c.at("layer_height")) : std::nullopt;
        if (h && std::abs(*h - layerHeight) < 1e-9) {
            ofHeight.push_back(p);
        } else if (h) {
            heights.push_back(fmt::format("{:g}", *h));
        }
    }
    if (ofHeight.empty()) {
        std::sort(heights.begin(), heights.end());
        heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
        throw Error(ErrorCode::InvalidInput,
                    fmt::format("--printer '{}' has no print preset of {:g} mm layers "
                                "(--layer-height): its presets have {} mm",
                                printer, layerHeight, listing(heights)));
    }
    const std::string byDefault = printerConfig.count("default_print_profile")
                                      ? unquoted(printerConfig["default_print_profile"])
                                      : "";
    out.print = std::find(ofHeight.begin(), ofHeight.end(), byDefault) != ofHeight.end()
                    ? byDefault
                    : ofHeight.front();
    const Config printConfig = resolve(*bundle, "print", out.print);
    // The filament: of --filament's type and offered for the printer and the print; the
    // printer's default if it is one, else "Generic TYPE", else the first.
    std::string type = filament;
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    std::vector<std::string> ofType;
    for (const std::string& f : presets(*bundle, "filament")) {
        const Config c = resolve(*bundle, "filament", f);
        const auto t = c.find("filament_type");
        if (t != c.end() && unquoted(t->second) == type &&
            offered(c, printer, printerConfig, &printConfig)) {
            ofType.push_back(f);
        }
    }
    if (ofType.empty()) {
        throw Error(ErrorCode::InvalidInput, "--printer '" + printer + "' has no " + type +
                                                 " filament preset (--filament) in its bundle");
    }
    const std::string defaultFilament = printerConfig.count("default_filament_profile")
                                            ? unquoted(printerConfig["default_filament_profile"])
                                            : "";
    const std::string generic = "Generic " + type;
    out.filament =
        std::find(ofType.begin(), ofType.end(), defaultFilament) != ofType.end() ? defaultFilament
        : std::find(ofType.begin(), ofType.end(), generic) != ofType.end()       ? generic
                                                                                 : ofType.front();
    // Flattened: the printer's keys, the print's over them, the filament's over both, as
    // PrusaSlicer holds them; the presets' names where its G-code templates look for them.
    for (const Config* c : {static_cast<const Config*>(&printerConfig), &printConfig}) {
        for (const auto& [k, v] : *c) {
            out.config[k] = v;
        }
    }
    for (const auto& [k, v] : resolve(*bundle, "filament", out.filament)) {
        out.config[k] = v;
    }
    for (const char* k :
         {"compatible_printers", "compatible_printers_condition", "compatible_prints",
          "compatible_prints_condition", "renamed_from", "default_print_profile",
          "default_filament_profile", "num_extruders", "alias"}) {
        out.config.erase(k);
    }
    out.config["printer_settings_id"] = printer;
    out.config["print_settings_id"] = out.print;
    out.config["filament_settings_id"] = out.filament;
    out.config["support_material"] = "0"; // the hubs are made to print without
    const auto [w, d] = bedOf(out.config["bed_shape"]);
    out.bedWidth = w;
    out.bedDepth = d;
    out.bedHeight = number(out.config["max_print_height"]).value_or(0);
    out.estimate = estimateOf(out.config, layerHeight);
    return out;
}

} // namespace geodome::cli
