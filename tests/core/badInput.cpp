// The catalogue of bad inputs (tests/badInput/catalogue, described in tests/badInput/README.md):
// every malformed file is refused with an aqua::FatalIOError that names the file, the line and
// the reason: never a crash, another kind of exception, or silence.
#include "animateBoundary.hpp"
#include "computeSkinWeights.hpp"
#include "dictionaryIO.hpp"
#include "fieldFile.hpp"
#include "meshMotion.hpp"
#include "polyMesh.hpp"
#include "scanToMesh2D.hpp"
#include "testHelpers.hpp"
#include "time.hpp"

#include <algorithm>
#include <cxxabi.h>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <typeinfo>

using namespace aqua;

namespace fs = std::filesystem;

namespace
{

const fs::path catalogueDir = fs::path(AQUA_TEST_DATA) / "badInput";

//- One case of the catalogue: `<kind> <path> <line> <reason>[ && <reason>...]`.
struct BadInputCase
{
    std::string name;                   // test name: kind folder and case, e.g. polyMesh_faceTwoPoints
    std::string kind;                   // dictionary, controlDict, polyMesh or field
    std::string fieldType;              // field: scalar or vector
    std::size_t fieldSize = 0;          // field: the number of values the mesh needs
    std::string path;                   // the file the error must name, relative to catalogueDir
    int line = 0;                       // a line the error's line range must include; 0: none
    std::vector<std::string> reasons;   // texts the message must contain
    std::string knownBug;               // the comment above a KNOWN_BUG case: skipped with it
    int catalogueLine = 0;
    std::string malformed;              // why the catalogue line itself cannot be read
};

void PrintTo(const BadInputCase& c, std::ostream* os)
{
    *os << c.path;
}

std::string trim(const std::string& s)
{
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> splitReasons(const std::string& s)
{
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t at; (at = s.find(" && ", from)) != std::string::npos; from = at + 4)
    {
        parts.push_back(trim(s.substr(from, at - from)));
    }
    parts.push_back(trim(s.substr(from)));
    return parts;
}

//- Fill the kind, path, line and reasons of `c` from a catalogue line (KNOWN_BUG removed).
void parseCaseLine(const std::string& text, BadInputCase& c)
{
    std::istringstream is(text);
    std::string kind, lineWord;
    is >> kind >> c.path >> lineWord;
    std::string rest;
    std::getline(is, rest);

    // The name: the kind's folder and the case, e.g. polyMesh/faceTwoPoints/faces -> polyMesh_faceTwoPoints.
    const fs::path p(c.path);
    auto it = p.begin();
    for (int i = 0; i < 2 && it != p.end(); ++i, ++it)
    {
        if (i) c.name += '_';
        c.name += it->string();
    }

    if (lineWord.empty() || lineWord.size() > 9 || lineWord.find_first_not_of("0123456789") != std::string::npos)
    {
        c.malformed = "expected '<kind> <path> <line> <reason>', the line is not a number";
        return;
    }
    c.line = std::stoi(lineWord);
    c.reasons = splitReasons(rest);
    if (c.reasons.front().empty()) c.malformed = "no reason to look for in the message";

    c.kind = kind.substr(0, kind.find(':'));
    if (c.kind == "field")
    {
        // field:<scalar|vector>:<size>
        const auto first = kind.find(':');
        const auto second = first == std::string::npos ? first : kind.find(':', first + 1);
        const std::string size = second == std::string::npos ? "" : kind.substr(second + 1);
        if (second != std::string::npos) c.fieldType = kind.substr(first + 1, second - first - 1);
        if ((c.fieldType != "scalar" && c.fieldType != "vector") || size.empty() || size.size() > 12
         || size.find_first_not_of("0123456789") != std::string::npos)
        {
            c.malformed = "a field case is field:scalar:<size> or field:vector:<size>, found " + kind;
            return;
        }
        c.fieldSize = std::stoul(size);
    }
    else if (kind != "dictionary" && kind != "controlDict" && kind != "polyMesh" && kind != "scanToMeshDict"
          && kind != "dynamicMeshDict" && kind != "skinWeightsDict" && kind != "animateBoundaryDict")
    {
        c.malformed = "unknown kind " + kind + " (dictionary controlDict polyMesh scanToMeshDict dynamicMeshDict skinWeightsDict animateBoundaryDict field:<type>:<size>)";
    }
}

//- The catalogue's cases, in order. A comment block directly above a KNOWN_BUG case is its note.
std::vector<BadInputCase> readCatalogue()
{
    std::vector<BadInputCase> cases;
    std::ifstream is(catalogueDir / "catalogue");
    if (!is)
    {
        BadInputCase c;
        c.name = "catalogueMissing";
        c.malformed = "cannot open " + (catalogueDir / "catalogue").string();
        return {c};
    }
    std::string comment;
    std::map<std::string, int> names;
    int lineNo = 0;
    for (std::string raw; std::getline(is, raw);)
    {
        ++lineNo;
        const std::string text = trim(raw);
        if (text.empty())
        {
            comment.clear();
            continue;
        }
        if (text[0] == '#')
        {
            comment += (comment.empty() ? "" : " ") + trim(text.substr(1));
            continue;
        }
        BadInputCase c;
        c.catalogueLine = lineNo;
        const std::string marker = "KNOWN_BUG ";
        if (text.rfind(marker, 0) == 0)
        {
            c.knownBug = comment.empty() ? "(no note above the case in the catalogue)" : comment;
            parseCaseLine(text.substr(marker.size()), c);
        }
        else
        {
            parseCaseLine(text, c);
        }
        comment.clear();
        for (char& ch : c.name)
        {
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        }
        if (c.name.empty()) c.name = "line";
        if (names[c.name]++) c.name += "_line" + std::to_string(lineNo);
        cases.push_back(std::move(c));
    }
    return cases;
}

std::string typeName(const std::exception& e)
{
    int status = 0;
    std::unique_ptr<char, void (*)(void*)> name
    (
        abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), std::free
    );
    return status == 0 && name ? name.get() : typeid(e).name();
}

//- Read the case's input as the application would; it is expected to throw.
void readInput(const BadInputCase& c)
{
    const fs::path file = catalogueDir / c.path;
    if (c.kind == "dictionary")
    {
        readDictionary(file);
    }
    else if (c.kind == "controlDict")
    {
        std::ostringstream log;
        Time runTime(file.parent_path().parent_path(), log);
    }
    else if (c.kind == "polyMesh")
    {
        PolyMesh::read(file.parent_path());
    }
    else if (c.kind == "scanToMeshDict")
    {
        const fs::path caseDir = file.parent_path().parent_path();
        readScanToMeshInput(readDictionary(file, caseDir), caseDir);
    }
    else if (c.kind == "dynamicMeshDict")
    {
        // the mesh motion of a case with the 2x2x1 mesh of polyMesh/valid (cellZone "left")
        PolyMesh mesh = PolyMesh::read(catalogueDir / "polyMesh/valid");
        mesh.cellZones.push_back({"left", {0, 2}, {}});
        readMeshMotion(file.parent_path().parent_path(), mesh);
    }
    else if (c.kind == "skinWeightsDict")
    {
        readSkinWeightSettings(readDictionary(file), PolyMesh::read(catalogueDir / "polyMesh/valid"));
    }
    else if (c.kind == "animateBoundaryDict")
    {
        readAnimateBoundarySettings(readDictionary(file));
    }
    else if (c.fieldType == "scalar")
    {
        FieldFile::read(file).internalField<double>(c.fieldSize);
    }
    else
    {
        FieldFile::read(file).internalField<Vector>(c.fieldSize);
    }
}

std::string lineRange(const SourceLocation& w)
{
    if (w.firstLine <= 0) return "no line";
    if (w.lastLine > w.firstLine) return "lines " + std::to_string(w.firstLine) + " to " + std::to_string(w.lastLine);
    return "line " + std::to_string(w.firstLine);
}

void expectFileLineAndReason(const BadInputCase& c, const FatalIOError& e)
{
    const std::string message = std::string("\nThe message was:\n") + e.what();

    const std::string named = fs::path(e.where().file).lexically_normal().generic_string();
    const std::string wanted = fs::path(c.path).lexically_normal().generic_string();
    EXPECT_TRUE(named == wanted || named.ends_with("/" + wanted))
        << "the error names the file " << named << ", not " << wanted << message;

    if (c.line > 0)
    {
        const int first = e.where().firstLine;
        const int last = std::max(e.where().lastLine, first);
        EXPECT_TRUE(first > 0 && first <= c.line && c.line <= last)
            << "the error gives " << lineRange(e.where()) << ", which does not include line " << c.line
            << message;
    }

    for (const auto& reason : c.reasons)
    {
        EXPECT_NE(std::string(e.what()).find(reason), std::string::npos)
            << "the message does not say \"" << reason << "\"" << message;
    }
}

class BadInput : public testing::TestWithParam<BadInputCase> {};

} // namespace

TEST_P(BadInput, isRefusedNamingFileLineAndReason)
{
    const BadInputCase& c = GetParam();
    ASSERT_TRUE(c.malformed.empty())
        << "tests/badInput/catalogue line " << c.catalogueLine << ": " << c.malformed;
    if (!c.knownBug.empty())
    {
        GTEST_SKIP() << "KNOWN_BUG " << c.path << ": " << c.knownBug;
    }
    try
    {
        readInput(c);
        ADD_FAILURE() << c.path << " was read without an error";
    }
    catch (const FatalIOError& e)
    {
        expectFileLineAndReason(c, e);
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << c.path << " threw " << typeName(e) << " instead of aqua::FatalIOError:\n" << e.what();
    }
    catch (...)
    {
        ADD_FAILURE() << c.path << " threw something that is not a std::exception";
    }
}

INSTANTIATE_TEST_SUITE_P
(
    catalogue,
    BadInput,
    testing::ValuesIn(readCatalogue()),
    [](const testing::TestParamInfo<BadInputCase>& param) { return param.param.name; }
);

// The inputs the cases were made from read without error, so each case fails for its one defect.
TEST(badInputCatalogue, validInputsRead)
{
    const PolyMesh mesh = PolyMesh::read(catalogueDir / "polyMesh/valid");
    EXPECT_EQ(mesh.nCells(), 4);
    EXPECT_EQ(mesh.nFaces(), 20);
    EXPECT_EQ(mesh.nInternalFaces(), 4);

    EXPECT_EQ(FieldFile::read(catalogueDir / "field/valid").internalField<double>(4),
              (std::vector<double>{1, 2, 3, 4}));
    EXPECT_EQ(FieldFile::read(catalogueDir / "field/validVector").internalField<Vector>(4),
              std::vector<Vector>(4, Vector{0, 0, 0}));

    readSkinWeightSettings(readDictionary(catalogueDir / "skinWeightsDict/valid/system/skinWeightsDict"), mesh);
    readAnimateBoundarySettings(readDictionary(catalogueDir / "animateBoundaryDict/valid/system/animateBoundaryDict"));

    std::ostringstream log;
    const Time runTime(catalogueDir / "controlDict/valid", log);
    EXPECT_EQ(runTime.deltaT(), 0.005);
    EXPECT_EQ(runTime.endTime(), 0.5);
    EXPECT_EQ(runTime.writeControl(), Time::WriteControl::timeStep);
}

// Every file and folder of the catalogue is a case of it (a forgotten case would never run).
TEST(badInputCatalogue, listsEveryCase)
{
    const auto cases = readCatalogue();
    EXPECT_GE(cases.size(), 25u);
    for (const char* kind : {"dictionary", "controlDict", "polyMesh", "field", "scanToMeshDict", "dynamicMeshDict",
                             "skinWeightsDict", "animateBoundaryDict"})
    {
        for (const auto& entry : fs::directory_iterator(catalogueDir / kind))
        {
            const std::string name = entry.path().filename().string();
            if (name.rfind("valid", 0) == 0) continue;
            const std::string prefix = std::string(kind) + "/" + name;
            const bool listed = std::any_of(cases.begin(), cases.end(), [&](const BadInputCase& c)
            {
                return c.path == prefix || c.path.rfind(prefix + "/", 0) == 0;
            });
            EXPECT_TRUE(listed) << "tests/badInput/" << prefix << " is not in tests/badInput/catalogue";
        }
    }
}
