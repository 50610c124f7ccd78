#include "build_folder.hpp"

#include "core/error.hpp"
#include "interrupt.hpp"
#include "output_file.hpp"

namespace geodome::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifestName = "geodome.json";

} // namespace

std::optional<Manifest> readManifest(const fs::path& dir) {
    const fs::path p = dir / kManifestName;
    switch (entryAt(p)) {
    case Entry::None:
        return std::nullopt;
    case Entry::File:
        break;
    default:
        throw Error(ErrorCode::InvalidInput,
                    p.string() + " is not a plain file; geodome reads only plain files there");
    }
    try {
        return parseManifest(readFile(p));
    } catch (const Error& e) {
        throw Error(ErrorCode::InvalidInput, dir.string() + "/" + e.what());
    }
}

RebuildPlan planRebuild(const fs::path& dir, const std::vector<ProjectFile>& files, bool force) {
    RebuildPlan plan;
    try {
        plan.previous = readManifest(dir);
    } catch (const Error&) {
        if (!force) {
            throw;
        }
    }
    for (const ProjectFile& f : files) {
        plan.sha256[f.name] = sha256Hex(f.text);
    }
    for (const ProjectFile& f : files) {
        const Entry kind = entryAt(dir / f.name);
        if (kind == Entry::Folder || kind == Entry::Other) {
            throw OutputError("cannot write " + (dir / f.name).string() +
                              ": it is there and not a file");
        }
        const bool listed = plan.previous && plan.previous->find(f.name);
        if (kind != Entry::None && !listed && !force) {
            throw Error(ErrorCode::InvalidInput,
                        (dir / f.name).string() +
                            " is not from an earlier geodome build of this folder; geodome will "
                            "not overwrite it (build into an empty folder, or add --force)");
        }
    }
    if (!plan.previous) {
        return plan;
    }
    for (const ManifestFile& old : plan.previous->files) {
        const fs::path p = dir / old.name;
        const Entry kind = entryAt(p);
        if (kind == Entry::None) {
            continue;
        }
        if (kind != Entry::File) {
            if (!plan.sha256.count(old.name)) {
                continue; // a link or folder in its place now: the maker's, left alone
            }
            throw OutputError("cannot write " + p.string() + ": it is there and not a file");
        }
        const std::string now = sha256Hex(readFile(p));
        // Unchanged, or already what this build writes (a build that stopped halfway).
        const auto writes = plan.sha256.find(old.name);
        const bool ours =
            now == old.sha256 || (writes != plan.sha256.end() && writes->second == now);
        if (!ours && !force) {
            throw Error(ErrorCode::InvalidInput,
                        p.string() + " was changed since geodome wrote it; move your edits "
                                     "elsewhere, or rebuild with --force to replace them");
        }
        if (writes == plan.sha256.end()) {
            plan.stale.push_back(old.name);
        }
    }
    return plan;
}

void writeBuild(const fs::path& dir, const std::vector<ProjectFile>& files, const RebuildPlan& plan,
                Manifest& manifest) {
    const InterruptGuard guard; // a signal now waits until the folder is whole again
    for (const ProjectFile& f : files) {
        writeFileAtomically(dir / f.name, [&](std::ostream& out) { out << f.text; });
        manifest.recordHash(f.name, plan.sha256.at(f.name));
    }
    for (const std::string& name : plan.stale) {
        std::error_code ec;
        fs::remove(dir / name, ec);
        if (ec) {
            throw OutputError("cannot remove " + (dir / name).string() +
                              ", left from the previous build: " + ec.message());
        }
    }
    writeManifest(dir, manifest);
    throwIfInterrupted();
}

void writeManifest(const fs::path& dir, const Manifest& manifest) {
    const std::string text = manifestText(manifest);
    writeFileAtomically(dir / kManifestName, [&](std::ostream& out) { out << text; });
}

} // namespace geodome::cli
