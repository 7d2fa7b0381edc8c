// A main for the fuzz targets without libFuzzer (any compiler, e.g. the sanitizer build of
// ./Alltest): every file of the given corpus folders is run once, then `-mutations N` random
// mutations of them (bit flips, byte changes, insertions, deletions, repeated and spliced
// chunks; seeded by `-seed S`, so a failure can be replayed). A bug aborts the program (the
// target lets anything but an aqua::Error through; the sanitizers report the rest); each input
// also has `-timeout T` seconds before it counts as a hang.
//
//     replayFuzzDictionary -mutations 2000 tests/fuzz/corpus/dictionary tests/badInput/dictionary
#include "fuzzTarget.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{

using Bytes = std::vector<uint8_t>;

Bytes readBytes(const std::filesystem::path& file)
{
    std::ifstream is(file, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

std::vector<Bytes> readCorpus(const std::vector<std::string>& paths)
{
    std::vector<Bytes> corpus;
    for (const auto& p : paths)
    {
        if (std::filesystem::is_directory(p))
        {
            std::vector<std::filesystem::path> files;
            for (const auto& e : std::filesystem::recursive_directory_iterator(p))
            {
                if (e.is_regular_file()) files.push_back(e.path());
            }
            std::sort(files.begin(), files.end());
            for (const auto& f : files) corpus.push_back(readBytes(f));
        }
        else if (std::filesystem::is_regular_file(p))
        {
            corpus.push_back(readBytes(p));
        }
        else
        {
            std::cerr << "No corpus file or folder " << p << '\n';
            std::exit(2);
        }
    }
    return corpus;
}

Bytes mutate(const std::vector<Bytes>& corpus, std::mt19937_64& rng)
{
    auto pick = [&](std::size_t n) { return n == 0 ? std::size_t(0) : std::size_t(rng() % n); };
    Bytes b = corpus[pick(corpus.size())];
    const int nEdits = 1 + int(pick(8));
    for (int e = 0; e < nEdits; ++e)
    {
        switch (pick(7))
        {
            case 0: if (!b.empty()) b[pick(b.size())] ^= uint8_t(1u << pick(8)); break;
            case 1: if (!b.empty()) b[pick(b.size())] = uint8_t(rng()); break;
            case 2: b.insert(b.begin() + long(pick(b.size() + 1)), uint8_t(rng())); break;
            case 3:
                if (!b.empty())
                {
                    const std::size_t at = pick(b.size());
                    b.erase(b.begin() + long(at), b.begin() + long(std::min(b.size(), at + 1 + pick(16))));
                }
                break;
            case 4:     // repeat a chunk
                if (!b.empty())
                {
                    const std::size_t at = pick(b.size()), n = std::min(b.size() - at, 1 + pick(64));
                    const Bytes chunk(b.begin() + long(at), b.begin() + long(at + n));
                    b.insert(b.begin() + long(pick(b.size() + 1)), chunk.begin(), chunk.end());
                }
                break;
            case 5:     // splice with another input
            {
                const Bytes& other = corpus[pick(corpus.size())];
                if (!other.empty())
                {
                    const std::size_t at = pick(other.size());
                    b.resize(pick(b.size() + 1));
                    b.insert(b.end(), other.begin() + long(at), other.end());
                }
                break;
            }
            case 6:     // an interesting byte: a delimiter of the formats
            {
                static const char special[] = "{}();$#\"/*\n\t 0-9eE.,:";
                b.insert(b.begin() + long(pick(b.size() + 1)), uint8_t(special[pick(sizeof(special) - 1)]));
                break;
            }
        }
    }
    return b;
}

} // namespace

int main(int argc, char** argv)
{
    long mutations = 0;
    unsigned long seed = 1;
    unsigned timeout = 20;
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "-mutations" && i + 1 < argc) mutations = std::stol(argv[++i]);
        else if (a == "-seed" && i + 1 < argc) seed = std::stoul(argv[++i]);
        else if (a == "-timeout" && i + 1 < argc) timeout = unsigned(std::stoul(argv[++i]));
        else paths.push_back(a);
    }
    if (paths.empty())
    {
        std::cerr << "Usage: " << argv[0] << " [-mutations N] [-seed S] [-timeout T] corpusDirOrFile...\n";
        return 2;
    }
    const std::vector<Bytes> corpus = readCorpus(paths);
    if (corpus.empty())
    {
        std::cerr << "The corpus is empty\n";
        return 2;
    }

    // A hang is a bug: SIGALRM's default action ends the program with a non-zero status.
    std::mt19937_64 rng(seed);
    long runs = 0;
    for (const Bytes& input : corpus)
    {
        ::alarm(timeout);
        LLVMFuzzerTestOneInput(input.data(), input.size());
        ++runs;
    }
    // Each mutation is kept on disk while it runs, so that a failing one can be replayed.
    const std::filesystem::path current = aqua::fuzz::scratchDir() / "currentMutation";
    if (mutations > 0) std::cerr << "A failing mutation is left in " << current << '\n';
    for (long m = 0; m < mutations; ++m)
    {
        const Bytes input = mutate(corpus, rng);
        std::ofstream(current, std::ios::binary | std::ios::trunc)
            .write(reinterpret_cast<const char*>(input.data()), std::streamsize(input.size()));
        ::alarm(timeout);
        LLVMFuzzerTestOneInput(input.data(), input.size());
        ++runs;
    }
    ::alarm(0);
    std::filesystem::remove_all(aqua::fuzz::scratchDir());
    std::cout << argv[0] << ": " << runs << " inputs (" << corpus.size() << " from the corpus, " << mutations
              << " mutations, seed " << seed << "), no failure\n";
    return 0;
}
