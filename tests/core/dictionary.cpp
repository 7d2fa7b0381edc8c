// Tests of the dictionary reader and writer: OpenFOAM v1912 syntax, round trips, lookups.
#include "dictionaryIO.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace aqua;

namespace
{

Dictionary parse(const std::string& text, const std::string& name = "case/system/testDict")
{
    return parseDictionary(text, name);
}

std::string writeBody(const Dictionary& d, const WriteOptions& opts = {})
{
    std::ostringstream os;
    d.write(os, opts, 0);
    return os.str();
}

} // namespace

TEST(dictionary, keywordValueEntriesAndTypes)
{
    const auto d = parse(R"foam(
application     icoFoam;    // a comment
startTime       0;
endTime         0.5;
deltaT          1e-05;
/* a block
   comment */
title           "a quoted string with \"escapes\"";
runTimeModifiable true;
point           (1 2.5 -3e-1);
names           3(a b c);
values          (1 2 3 4);
same            4{0.5};
groups          List<word> 1(wall);     // as OpenFOAM writes a patch's inGroups
)foam");
    EXPECT_EQ(d.get<std::string>("application"), "icoFoam");
    EXPECT_EQ(d.get<int>("startTime"), 0);
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 0.5);
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 1e-5);
    EXPECT_EQ(d.get<std::string>("title"), "a quoted string with \"escapes\"");
    EXPECT_TRUE(d.get<bool>("runTimeModifiable"));
    EXPECT_EQ(d.get<Vector>("point"), (Vector{1, 2.5, -0.3}));
    EXPECT_EQ(d.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(d.get<std::vector<double>>("values").size(), 4u);
    EXPECT_EQ(d.get<std::vector<double>>("same"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_EQ(d.get<std::vector<std::string>>("groups"), (std::vector<std::string>{"wall"}));
    EXPECT_THROW(d.get<std::vector<double>>("groups"), FatalIOError);
    EXPECT_EQ(d.lookupEntry("endTime").where().firstLine, 4);
}

TEST(dictionary, nestedDictionariesAndWordsWithParentheses)
{
    const auto d = parse(R"foam(
divSchemes
{
    default         none;
    div(phi,U)      Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
)foam");
    const auto& div = d.subDict("divSchemes");
    EXPECT_EQ(div.lookupEntry("div(phi,U)").tokens().size(), 2u);
    EXPECT_EQ(div.name(), "case/system/testDict.divSchemes");
    EXPECT_EQ(d.subDict("laplacianSchemes").lookupEntry("default").tokens().size(), 3u);
}

TEST(dictionary, dimensionedEntries)
{
    const auto d = parse(R"foam(
nu              [0 2 -1 0 0 0 0] 1e-06;
nuOld           nu [0 2 -1 0 0 0 0] 2e-06;
nuPlain         3e-06;
g               [0 1 -2 0 0] (0 -9.81 0);
)foam");
    const auto nu = d.get<Dimensioned<double>>("nu");
    EXPECT_DOUBLE_EQ(nu.value, 1e-6);
    EXPECT_EQ(nu.dimensions.exponents[1], 2);
    EXPECT_EQ(nu.dimensions.exponents[2], -1);
    EXPECT_DOUBLE_EQ(d.get<Dimensioned<double>>("nuOld").value, 2e-6);
    EXPECT_EQ(d.get<Dimensioned<double>>("nuOld").name, "nu");
    EXPECT_DOUBLE_EQ(d.get<Dimensioned<double>>("nuPlain").value, 3e-6);
    EXPECT_EQ(d.get<Dimensioned<Vector>>("g").value, (Vector{0, -9.81, 0}));
}

TEST(dictionary, regularExpressionKeywords)
{
    const auto d = parse(R"foam(
solvers
{
    p { solver PCG; }
    "(U|k|epsilon)" { solver smoothSolver; }
    "(U|k)Final" { solver PBiCGStab; }
    ".*" { solver fallback; }
}
)foam");
    const auto& s = d.subDict("solvers");
    EXPECT_EQ(s.subDict("p").get<std::string>("solver"), "PCG");          // exact beats pattern
    EXPECT_EQ(s.subDict("k").get<std::string>("solver"), "fallback");      // last pattern wins
    EXPECT_EQ(s.subDict("UFinal").get<std::string>("solver"), "fallback");
    EXPECT_EQ(s.find("U")->keyword(), ".*");
    EXPECT_FALSE(s.entries()[1].matches("Ux"));   // patterns match whole keywords
}

TEST(dictionary, variablesInAllScopes)
{
    const auto d = parse(R"foam(
top             1;
a
{
    x           2;
    b
    {
        y       $x;        // found outwards
        z       $../x;     // parent, slash syntax
        w       $..x;      // parent, dot syntax
        v       $:top;     // from the top
        u       $:a.x;
        t       ${:a.x};
    }
    c           $b.y;
}
copy            { $a; extra 3; }
)foam");
    const auto& b = d.subDict("a").subDict("b");
    for (const char* k : {"y", "z", "w", "u", "t"}) EXPECT_EQ(b.get<int>(k), 2) << k;
    EXPECT_EQ(b.get<int>("v"), 1);
    EXPECT_EQ(d.subDict("a").get<int>("c"), 2);
    EXPECT_EQ(d.subDict("copy").get<int>("x"), 2);
    EXPECT_EQ(d.subDict("copy").get<int>("extra"), 3);
}

TEST(dictionary, removeAndMerge)
{
    const auto d = parse(R"foam(
a 1; b 2; c 3; cc 4;
#remove b
#remove ("c.*")
sub { p 1; q 2; }
sub { q 3; }
)foam");
    EXPECT_TRUE(d.found("a"));
    EXPECT_FALSE(d.found("b"));
    EXPECT_FALSE(d.found("c"));
    EXPECT_FALSE(d.found("cc"));
    EXPECT_EQ(d.subDict("sub").get<int>("p"), 1);   // merged
    EXPECT_EQ(d.subDict("sub").get<int>("q"), 3);   // later wins
}

TEST(dictionary, errorsNameFileLineAndKeyword)
{
    const auto d = parse("a 1;\nwriteControl xyz;\n");
    try
    {
        d.getChoice("writeControl", {"timeStep", "runTime", "adjustableRunTime"});
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.where().file, "case/system/testDict");
        EXPECT_EQ(e.where().firstLine, 2);
        EXPECT_EQ(e.keyword(), "writeControl");
        EXPECT_EQ(e.validChoices().size(), 3u);
        EXPECT_NE(std::string(e.what()).find("(timeStep runTime adjustableRunTime)"), std::string::npos);
    }
    EXPECT_THROW(d.get<double>("missing"), FatalIOError);
    EXPECT_THROW(d.get<std::string>("a"), FatalIOError);
}

TEST(dictionary, regularExpressionCountsAreLimited)
{
    // libstdc++ reads these counts without an overflow check (found by tests/fuzz: UBSan)
    EXPECT_THROW(parse("\"a\\33333333333333333333\" 1;\n"), FatalIOError);
    EXPECT_THROW(parse("\"a{99999999999999999999}\" 1;\n"), FatalIOError);
    EXPECT_THROW(parse("\"a{2,5000}\" 1;\n"), FatalIOError);
    try
    {
        parse("x 1;\n\"p{1,1001}\" 2;\n");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.where().firstLine, 2);
        EXPECT_NE(std::string(e.what()).find("repetition count above 1000"), std::string::npos) << e.what();
    }
    EXPECT_EQ(parse("\"(a)b{1,3}\\1\" 1;\n").get<int>("abba"), 1);    // ordinary counts and back-references work
    EXPECT_EQ(parse("\"p[{]12345\" 1;\n").get<int>("p{12345"), 1);       // digits in a bracket expression are literal
}

TEST(dictionary, nestedVariableExpansionsAreLimited)
{
    // Each line doubles the value: 40 lines would be 2^40 tokens; the read stops at a million
    // with the file, the line and the variable.
    auto doubling = [](int levels, bool dictionaries)
    {
        std::string text = dictionaries ? "v0 { a 1; }\n" : "v0 1;\n";
        for (int i = 1; i <= levels; ++i)
        {
            const std::string prev = "v" + std::to_string(i - 1);
            text += dictionaries ? "v" + std::to_string(i) + " { x { $" + prev + " } y { $" + prev + " } }\n"
                                 : "v" + std::to_string(i) + " $" + prev + " $" + prev + ";\n";
        }
        return text;
    };
    EXPECT_EQ(parse(doubling(10, false)).lookupEntry("v10").tokens().size(), 1024u);   // ordinary nesting works
    for (bool dictionaries : {false, true})
    {
        try
        {
            parse(doubling(40, dictionaries));
            FAIL() << "no error";
        }
        catch (const FatalIOError& e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find("more than 1000000 tokens"), std::string::npos) << what;
            EXPECT_NE(what.find("$v1"), std::string::npos) << what;
            EXPECT_GT(e.where().firstLine, 15);
            EXPECT_LT(e.where().firstLine, 22);
        }
    }
}

TEST(dictionary, aMisspeltKeywordIsNamedWithItsLine)
{
    const auto d = parse("endTime 1;\nwriteIntervall 2;\nPeriod 3;\nx 1;\n");
    auto message = [&](const char* key)
    {
        try
        {
            d.get<double>(key);
        }
        catch (const FatalIOError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("writeInterval").find("did you mean 'writeIntervall' (line 2)?"), std::string::npos);   // insertion
    EXPECT_NE(message("period").find("did you mean 'Period' (line 3)?"), std::string::npos);                  // case
    EXPECT_NE(message("endTiem").find("did you mean 'endTime' (line 1)?"), std::string::npos);                // swap
    EXPECT_EQ(message("deltaT").find("did you mean"), std::string::npos);      // nothing near: no guess
    EXPECT_EQ(message("y").find("did you mean"), std::string::npos);           // short keywords need a near match
}

TEST(dictionary, writeReadWriteIsByteIdentical)
{
    const auto d = parse(R"foam(
a               1;
b               1.50;
c               1e-06;
v               (0 0 1);
s               "quoted";
"(p|U)"         { solver PCG; tolerance 1e-6; }
list            3(1 2 3);
dims            [0 2 -1 0 0 0 0];
sub
{
    div(phi,U)      Gauss linearUpwind grad(U);
    inner { x 1; }
}
)foam");
    const std::string once = writeBody(d);
    const std::string twice = writeBody(parse(once));
    EXPECT_EQ(once, twice);
    EXPECT_NE(once.find("b               1.50;"), std::string::npos);   // spelling kept
}

TEST(dictionary, programmerCheckReportsWhere)
{
    try
    {
        AQUA_CHECK(1 + 1 == 3, "arithmetic");
        FAIL();
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("1 + 1 == 3"), std::string::npos);
        EXPECT_NE(m.find("dictionary.cpp"), std::string::npos);
        EXPECT_NE(m.find("TestBody"), std::string::npos);
    }
}
