#include "build_folder.hpp"

#include "core/error.hpp"
#include "emit/bom_writer.hpp"
#include "interrupt.hpp"

#include <algorithm>
#include <set>

namespace geodome::cli {
namespace {

constexpr const char* kManifestName = "geodome.json";

} // namespace

std::optional<Manifest> readManifest(const Folder& dir) {
    const std::optional<std::string> text = dir.read(kManifestName, kMaxManifest);
    if (!text) {
        return std::nullopt;
    }
    try {
        return parseManifest(*text);
    } catch (const Error& e) {
        throw Error(ErrorCode::InvalidInput, dir.shown(e.what()));
    }
}

RebuildPlan planRebuild(const Folder& dir, const std::vector<ProjectFile>& files, bool force) {
    RebuildPlan plan;
    try {
        plan.previous = readManifest(dir);
    } catch (const Error&) {
        if (!force) {
            throw;
        }
        // A manifest geodome cannot trust is the maker's file: it goes aside too.
        if (dir.entry(kManifestName) == Entry::File) {
            plan.replaced.push_back(kManifestName);
        }
    }
    for (const ProjectFile& f : files) {
        plan.sha256[f.name] = sha256Hex(f.text);
    }
    std::vector<std::string> problems; // every file in the way, for one refusal
    std::set<std::string> aside;
    for (const ProjectFile& f : files) {
        const Entry kind = dir.entry(f.name);
        if (kind == Entry::Folder || kind == Entry::Other) {
            throw OutputError("cannot write " + dir.shown(f.name) + ": it is there and not a file");
        }
        const bool listed = plan.previous && plan.previous->lists(f.name);
        if (kind != Entry::None && !listed) {
            problems.push_back(f.name + " is not from an earlier geodome build of this folder");
            aside.insert(f.name);
        }
    }
    if (plan.previous) {
        for (const std::string& name : plan.previous->names()) {
            const Entry kind = dir.entry(name);
            if (kind == Entry::None) {
                continue;
            }
            if (kind != Entry::File) {
                if (!plan.sha256.count(name)) {
                    continue; // a link or folder in its place now: the maker's, left alone
                }
                throw OutputError("cannot write " + dir.shown(name) +
                                  ": it is there and not a file");
            }
            const std::optional<std::string> bytes = dir.read(name, kMaxManifest * 64);
            if (!bytes) {
                continue; // gone since entry() looked
            }
            const std::string now = sha256Hex(*bytes);
            // Unchanged, what a build killed midway was writing (pending), or already what
            // this build writes.
            const auto writes = plan.sha256.find(name);
            const bool ours = plan.previous->owns(name, now) ||
                              (writes != plan.sha256.end() && writes->second == now);
            if (!ours) {
                problems.push_back(name + (plan.previous->find(name)
                                               ? " was changed since geodome wrote it"
                                               : " is not from an earlier geodome build of this "
                                                 "folder"));
                aside.insert(name);
            } else if (writes == plan.sha256.end()) {
                plan.stale.push_back(name);
            }
        }
    }
    if (!problems.empty() && !force) {
        std::string list;
        for (const std::string& p : problems) {
            list += (list.empty() ? "" : "; ") + p;
        }
        throw Error(ErrorCode::InvalidInput,
                    "in " + dir.path() + ": " + list +
                        ". Move your edits elsewhere, build into an empty folder, or rebuild "
                        "with --force, which moves " +
                        (problems.size() == 1 ? "it" : "them") + " into " +
                        dir.shown(".geodome-replaced") + "/<UTC time>/");
    }
    plan.replaced.insert(plan.replaced.end(), aside.begin(), aside.end());
    return plan;
}

std::string writeBuild(const Folder& dir, const std::vector<ProjectFile>& files,
                       const RebuildPlan& plan, Manifest& manifest) {
    const InterruptGuard guard; // a signal now waits until the folder is whole again
    for (const ProjectFile& f : files) {
        manifest.recordHash(f.name, plan.sha256.at(f.name));
    }
    // The manifest's text is made before the first write, so that nothing in it (a name, a
    // path) can fail after the folder has changed.
    const std::string manifestBytes = manifestText(manifest);
    const std::string aside =
        plan.replaced.empty() ? std::string() : dir.moveAside(plan.replaced, utcStamp());
    // What the folder holds as it goes: the previous build's files, then each new one as it
    // lands. If a write fails (a full disk), this is written as the manifest if there is
    // room, so that the folder stays one a rebuild can take over.
    Manifest now;
    if (plan.previous) {
        now = *plan.previous;
        for (auto* list : {&now.files, &now.pending}) {
            std::erase_if(*list, [&](const ManifestFile& f) {
                return std::find(plan.replaced.begin(), plan.replaced.end(), f.name) !=
                       plan.replaced.end();
            });
        }
    }
    now.version = manifest.version;
    now.command = manifest.command;
    now.arguments = manifest.arguments;
    now.options = manifest.options;
    for (const ProjectFile& f : files) {
        now.expect(f.name, plan.sha256.at(f.name));
    }
    try {
        // First what is about to land: killed anywhere from here on (kill -9, a power cut),
        // the folder's every file is still one the manifest owns.
        writeManifest(dir, now);
        for (const ProjectFile& f : files) {
            dir.write(f.name, f.text);
            now.recordHash(f.name, plan.sha256.at(f.name));
        }
        for (const std::string& name : plan.stale) {
            dir.remove(name);
        }
        dir.write(kManifestName, manifestBytes);
    } catch (const OutputError&) {
        try {
            writeManifest(dir, now);
        } catch (const std::exception&) {
            // no room even for that: the error that stopped the build is the one to tell
        }
        throw;
    }
    throwIfInterrupted();
    return aside;
}

void writeManifest(const Folder& dir, const Manifest& manifest) {
    dir.write(kManifestName, manifestText(manifest));
}

void writeOwned(const Folder& dir, Manifest& manifest, const std::string& name,
                const std::string& bytes) {
    manifest.expect(name, sha256Hex(bytes));
    writeManifest(dir, manifest);
    dir.write(name, bytes);
    manifest.record(name, bytes);
    writeManifest(dir, manifest);
}

void removeUnwritten(const Folder& dir, Manifest* manifest, const std::vector<std::string>& before,
                     const std::vector<std::string>& written) {
    for (const std::string& name : before) {
        if (std::find(written.begin(), written.end(), name) != written.end()) {
            continue;
        }
        // The file first: killed in between, the manifest lists a file that is gone, which
        // a later build or render passes over, never one it does not own.
        dir.remove(name);
        if (manifest) {
            for (auto* list : {&manifest->files, &manifest->pending}) {
                std::erase_if(*list, [&](const ManifestFile& f) { return f.name == name; });
            }
            writeManifest(dir, *manifest);
        }
    }
}

std::string claimOutputs(const Folder& dir, const std::optional<Manifest>& manifest,
                         const std::vector<std::string>& names, bool force,
                         const std::string& retry) {
    std::vector<std::string> problems, aside;
    for (const std::string& name : names) {
        const Entry kind = dir.entry(name);
        if (kind == Entry::None) {
            continue;
        }
        if (kind != Entry::File) {
            throw OutputError("cannot write " + dir.shown(name) +
                              ": it is there and not a plain file");
        }
        if (!manifest || !manifest->lists(name)) {
            problems.push_back(
                name + " is not geodome's (" +
                (manifest ? "geodome.json does not list it" : "the folder has no geodome.json") +
                ")");
        } else if (!manifest->owns(
                       name,
                       sha256Hex(dir.read(name, kMaxManifest * 64).value_or(std::string())))) {
            problems.push_back(name + " was changed since geodome wrote it");
        } else {
            continue;
        }
        aside.push_back(name);
    }
    if (problems.empty()) {
        return {};
    }
    if (!force) {
        std::string list;
        for (const std::string& p : problems) {
            list += (list.empty() ? "" : "; ") + p;
        }
        throw Error(ErrorCode::InvalidInput,
                    "in " + dir.path() + ": " + list + ". Move " +
                        (problems.size() == 1 ? "it" : "them") + " elsewhere, or " + retry +
                        " with --force, which moves " + (problems.size() == 1 ? "it" : "them") +
                        " into " + dir.shown(".geodome-replaced") + "/<UTC time>/");
    }
    return dir.moveAside(aside, utcStamp());
}

void updateBomFilament(const Folder& dir, Manifest& manifest, double cm3, double grams,
                       const std::string& material, bool sliced, std::size_t tooBig,
                       std::ostream& progress) {
    const ManifestFile* recorded = manifest.find("bom.csv");
    const std::optional<std::string> text = dir.read("bom.csv", kMaxManifest * 64);
    if (!recorded || !text) {
        return;
    }
    std::optional<std::string> csv;
    if (sha256Hex(*text) == recorded->sha256) {
        csv = bomCsvWithFilament(*text, cm3, grams, material, sliced, tooBig);
    }
    if (!csv) {
        progress << "bom.csv was changed after the build: its filament line is left as it is\n";
        return;
    }
    writeOwned(dir, manifest, "bom.csv", *csv);
}

} // namespace geodome::cli
