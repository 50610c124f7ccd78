#include "manifest.hpp"

#include "core/error.hpp"
#include "emit/file_names.hpp"

#include <algorithm>
#include <openssl/evp.h>

namespace geodome::cli {
namespace {

constexpr const char* kSchema = "geodome.build/1";

[[noreturn]] void bad(const std::string& why) {
    throw Error(ErrorCode::InvalidInput, "geodome.json is not a geodome build manifest: " + why);
}

bool isHash(const std::string& s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

} // namespace

namespace {

// name's entry in list (sorted by name), or null.
const ManifestFile* entryIn(const std::vector<ManifestFile>& list, std::string_view name) {
    const auto it =
        std::lower_bound(list.begin(), list.end(), name,
                         [](const ManifestFile& f, std::string_view n) { return f.name < n; });
    return it != list.end() && it->name == name ? &*it : nullptr;
}

} // namespace

const ManifestFile* Manifest::find(std::string_view name) const {
    return entryIn(files, name);
}

namespace {

// list's entry for name, or where it goes.
std::vector<ManifestFile>::iterator place(std::vector<ManifestFile>& list, std::string_view name) {
    return std::lower_bound(list.begin(), list.end(), name,
                            [](const ManifestFile& f, std::string_view n) { return f.name < n; });
}

void put(std::vector<ManifestFile>& list, const std::string& name, const std::string& sha256) {
    const auto it = place(list, name);
    if (it != list.end() && it->name == name) {
        it->sha256 = sha256;
    } else {
        list.insert(it, {name, sha256});
    }
}

} // namespace

bool Manifest::lists(std::string_view name) const {
    return find(name) || entryIn(pending, name);
}

bool Manifest::owns(std::string_view name, std::string_view sha256) const {
    const ManifestFile *f = find(name), *p = entryIn(pending, name);
    return (f && f->sha256 == sha256) || (p && p->sha256 == sha256);
}

std::vector<std::string> Manifest::names() const {
    std::vector<std::string> out;
    for (const auto* list : {&files, &pending}) {
        for (const ManifestFile& f : *list) {
            out.push_back(f.name);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void Manifest::recordHash(const std::string& name, const std::string& sha256) {
    put(files, name, sha256);
    if (const auto it = place(pending, name); it != pending.end() && it->name == name) {
        pending.erase(it);
    }
}

void Manifest::expect(const std::string& name, const std::string& sha256) {
    put(pending, name, sha256);
}

std::string sha256Hex(std::string_view bytes) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
        throw std::runtime_error("SHA-256 failed");
    }
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < size; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 15];
    }
    return out;
}

std::string manifestText(const Manifest& m) {
    nlohmann::ordered_json j;
    j["schema"] = kSchema;
    j["geodome"] = m.version;
    j["command"] = m.command;
    j["arguments"] = m.arguments;
    j["options"] = m.options;
    auto& files = j["files"] = nlohmann::ordered_json::array();
    for (const ManifestFile& f : m.files) {
        files.push_back({{"name", f.name}, {"sha256", f.sha256}});
    }
    if (!m.pending.empty()) {
        auto& pending = j["pending"] = nlohmann::ordered_json::array();
        for (const ManifestFile& f : m.pending) {
            pending.push_back({{"name", f.name}, {"sha256", f.sha256}});
        }
    }
    return j.dump(2) + "\n";
}

Manifest parseManifest(std::string_view text) {
    const nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        bad("it is not a JSON object");
    }
    if (!j.contains("schema") || j["schema"] != kSchema) {
        bad(std::string("its schema is not ") + kSchema);
    }
    Manifest m;
    auto text_ = [&](const char* key) {
        if (!j.contains(key) || !j[key].is_string()) {
            bad(std::string("\"") + key + "\" is not a string");
        }
        return j[key].get<std::string>();
    };
    m.version = text_("geodome");
    m.command = text_("command");
    if (!j.contains("arguments") || !j["arguments"].is_array()) {
        bad("\"arguments\" is not a list");
    }
    for (const auto& a : j["arguments"]) {
        if (!a.is_string()) {
            bad("an argument is not a string");
        }
        m.arguments.push_back(a.get<std::string>());
    }
    m.options =
        j.contains("options") && j["options"].is_object() ? j["options"] : nlohmann::json::object();
    auto readFiles = [&](const char* key, std::vector<ManifestFile>& into) {
        for (const auto& f : j[key]) {
            if (!f.is_object() || !f.contains("name") || !f["name"].is_string() ||
                !f.contains("sha256") || !f["sha256"].is_string()) {
                bad("a file entry is not {\"name\": ..., \"sha256\": ...}");
            }
            ManifestFile mf{f["name"].get<std::string>(), f["sha256"].get<std::string>()};
            if (const std::string why = fileNameProblem(mf.name, ""); !why.empty()) {
                bad(why);
            }
            if (!isHash(mf.sha256)) {
                bad("the SHA-256 of " + mf.name + " is not 64 hex digits");
            }
            into.push_back(std::move(mf));
        }
        std::sort(into.begin(), into.end(),
                  [](const ManifestFile& a, const ManifestFile& b) { return a.name < b.name; });
        for (std::size_t i = 1; i < into.size(); ++i) {
            if (into[i].name == into[i - 1].name) {
                bad(into[i].name + " is listed twice");
            }
        }
    };
    if (!j.contains("files") || !j["files"].is_array()) {
        bad("\"files\" is not a list");
    }
    readFiles("files", m.files);
    if (j.contains("pending")) {
        if (!j["pending"].is_array()) {
            bad("\"pending\" is not a list");
        }
        readFiles("pending", m.pending);
    }
    return m;
}

} // namespace geodome::cli
