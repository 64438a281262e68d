// crackSurface: grow Iben & O'Brien surface cracks on a triangle mesh (thesis 3.3).
#include "crevasse/cracks/crackSurface.hpp"
#include "crevasse/cracks/output.hpp"
#include "crevasse/cracks/parameters.hpp"
#include "crevasse/surface/commandLine.hpp"
#include "crevasse/surface/fileIO.hpp"
#include "crevasse/surface/io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>
#include <vector>

using namespace crevasse;
using namespace crevasse::cracks;

namespace {

const char* kUsage = R"(Usage: crackSurface IN OUT [options]

Grow surface cracks (Iben & O'Brien 2006, thesis chapter 3.3) on the triangle mesh IN
(.off .obj .stl .ply .vtp) and write the cracked mesh to OUT (.vtp, or any mesh format).

Options:
  -dict FILE        parameters in OpenFOAM dictionary syntax; see below (without -dict: the
                    thesis presets, isotropic stress 1, toughness 0.02)
  -seed S           seed of the per-node toughness variation (overrides the dictionary)
  -openWidth W      move the two sides of every crack apart by W (overrides the dictionary)
  -cracks FILE      re-open a saved crack set on IN before growing (continue a run: IN is the
                    earlier, unopened output, with  stress { type field; field crackStress; })
  -saveCracks FILE  write the crack set (points, crack edges, tips) as text
  -help             this text

Dictionary keywords (the threshold is required, exactly one of the two; all others optional):
  tensileStrength 1e5;   the material's tensile strength sigma_t [Pa]: a node fails where the
                         stress across its crack plane passes it, on any mesh spacing
  toughness 0.02;        or the raw threshold on v+ [N/m] (about stress x edge length)
  stressShadow 0.05;     L [m]: a crack relieves the traction across it as exp(-x/L)
  flawSpacing 0.05;      [m], with tensileStrength: the correlation length of the strength's
                         scatter (toughnessVariation), a field of the material; default
                         stressShadow, one of the two required when toughnessVariation > 0
  stress { type isotropic; magnitude 1; }            sigma = c I
  stress { type directional; direction (1 0 0); magnitude 1; }   cracks orthogonal to d
  stress { type field; field stress; scale 1; }      the input's per-triangle symmTensor
  iterations 150;  splitsPerIteration 6;  relaxationSteps 3;
  relaxationRate 0.005;  propagation 0.95;  snapAngle 15;  boundarySnapAngle 25;
  clampFactor 8;  toughnessVariation 0.05;  seed 0;  openWidth 0;

Output: line cells for the crack edges (lineData crackId, crackLength), pointData
crackDistance (distance to the nearest crack edge) and crackTip, triangleData crackStress,
plus the input's fields. Errors: "Error: <file>: <what>" on stderr, exit code 1, no output.
OUT and the -saveCracks file must differ from each other and from every input (IN, -dict,
-cracks). They are written together when everything is computed: each to a temporary
first, then renamed into place (OUT first); an interrupted run leaves both as they were.
A -cracks set must belong to IN: a crack edge not found in IN is an error.
)";

struct Options {
    std::string in, out, dict, loadCracks, saveCracks;
    bool seedGiven = false, widthGiven = false;
    std::uint64_t seed = 0;
    double openWidth = 0.0;
};

[[noreturn]] void usageError(const std::string& what) {
    std::cerr << "Error: " << what << "\n(crackSurface -help for usage)\n";
    std::exit(1);
}

Options parseArguments(int argc, char** argv) {
    Options o;
    std::vector<std::string> positional;
    CommandLine args(argc, argv, kUsage, usageError);
    while (args.next()) {
        const std::string a = args.arg();
        auto value = [&]() { return args.value(); };
        if (a == "-dict") {
            o.dict = value();
        } else if (a == "-seed") {
            const std::string v = value();
            char* end = nullptr;
            errno = 0;
            const unsigned long long s = std::strtoull(v.c_str(), &end, 10);
            if (v.empty() || v[0] == '-' || *end != '\0' || errno == ERANGE) usageError("-seed: '" + v + "' is not a non-negative integer");
            o.seed = s;
            o.seedGiven = true;
        } else if (a == "-openWidth") {
            const std::string v = value();
            char* end = nullptr;
            o.openWidth = std::strtod(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !(o.openWidth >= 0.0) || !std::isfinite(o.openWidth))
                usageError("-openWidth: '" + v + "' is not a finite width >= 0");
            o.widthGiven = true;
        } else if (a == "-cracks") {
            o.loadCracks = value();
        } else if (a == "-saveCracks") {
            o.saveCracks = value();
        } else if (args.isOption()) {
            usageError("unknown option " + a);
        } else {
            positional.push_back(a);
        }
    }
    if (positional.size() != 2) usageError("expected IN and OUT");
    o.in = positional[0];
    o.out = positional[1];
    return o;
}

// No output over an input, and not both outputs to one file.
void refuseOverwrites(const Options& o) {
    const std::pair<const char*, std::string> inputs[] = {{"IN", o.in}, {"-dict", o.dict}, {"-cracks", o.loadCracks}};
    const std::pair<const char*, std::string> outputs[] = {{"OUT", o.out}, {"-saveCracks", o.saveCracks}};
    for (const auto& [outName, out] : outputs) {
        if (out.empty()) continue;
        for (const auto& [inName, in] : inputs)
            if (!in.empty() && sameFile(out, in))
                usageError(std::string(outName) + " " + out + " is the same file as " + inName + " " + in +
                           ": refusing to overwrite an input");
    }
    if (!o.saveCracks.empty() && sameFile(o.out, o.saveCracks))
        usageError("-saveCracks " + o.saveCracks + " is the same file as OUT " + o.out + ": both would be lost");
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parseArguments(argc, argv);
    refuseOverwrites(o);
    std::string context = o.in;  // the file an error is about
    try {
        CrackParameters params;
        if (!o.dict.empty()) {
            context = o.dict;
            params = readParametersFile(o.dict);
        }
        if (o.seedGiven) params.seed = o.seed;
        if (o.widthGiven) params.openWidth = o.openWidth;
        meshFormatOf(o.out);  // an unknown output extension fails before any work

        context = o.in;
        const TriangleMesh input = readMesh(o.in);
        CrackSurface cracks(input, params);
        if (!o.loadCracks.empty()) {
            context = o.loadCracks;
            const CrackSet set = readCrackSet(o.loadCracks);
            const int lost = cracks.applyCrackSet(set);
            if (lost > 0)
                throw CrackInputError(o.loadCracks + ": " + std::to_string(lost) + " of " + std::to_string(set.edges.size()) +
                                      " crack edges not found in " + o.in + " or not openable: the crack set belongs to " +
                                      "another mesh (give the unopened output of the run that saved it)");
        }
        context = o.in;
        cracks.run();
        CrackOutputOptions out;
        out.openWidth = params.openWidth;
        const TriangleMesh result = crackOutputMesh(cracks, out);
        // Mesh and crack set committed together: both complete before either is renamed.
        context = o.out;
        std::vector<PendingFile> files{{o.out, writeMeshToBuffer(result, meshFormatOf(o.out), {}, o.out)}};
        if (!o.saveCracks.empty()) files.push_back({o.saveCracks, formatCrackSet(cracks.crackSet())});
        writeFilesTogether(files);
        const auto& st = cracks.statistics();
        std::cout << "crackSurface: " << input.triangles.size() << " -> " << result.triangles.size() << " triangles, "
                  << st.splits << " splits in " << st.iterations << " iterations, " << cracks.crackCount()
                  << " cracks, " << result.lines.size() << " crack edges\n";
    } catch (const std::bad_alloc&) {
        std::cerr << "Error: " << context << ": not enough memory\n";
        return 1;
    } catch (const DictionaryError& e) {
        std::cerr << "Error: " << e.what() << "\n";  // already names file and line
        return 1;
    } catch (const MeshIOError& e) {
        std::cerr << "Error: " << e.what() << "\n";  // already names the file
        return 1;
    } catch (const std::exception& e) {
        const std::string what = e.what();
        if (what.compare(0, context.size(), context) == 0)
            std::cerr << "Error: " << what << "\n";
        else
            std::cerr << "Error: " << context << ": " << what << "\n";
        return 1;
    }
    return 0;
}
