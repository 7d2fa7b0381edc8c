#include "dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <ostream>
#include <sstream>

namespace aqua
{

// * * * * * * * * * * * * * * * * Entry  * * * * * * * * * * * * * * * * * //

namespace
{

//- The numbers std::regex reads as counts (a back-reference \N, a repetition {m,n}) are
//  parsed by libstdc++ without an overflow check (undefined behaviour: found by
//  tests/fuzz), and a large repetition takes its compiler minutes: they are limited here.
void checkPatternCounts(const std::string& keyword, const SourceLocation& where)
{
    constexpr std::size_t maxCount = 1000;
    auto fail = [&](const std::string& what)
    {
        throw FatalIOError("Invalid regular expression in quoted keyword \"" + keyword + "\": " + what, where, keyword);
    };
    bool inBrace = false, inBracket = false;
    for (std::size_t i = 0; i < keyword.size(); ++i)
    {
        const char c = keyword[i];
        const bool afterBackslash = c == '\\' && i + 1 < keyword.size() && std::isdigit(static_cast<unsigned char>(keyword[i + 1]));
        if (c == '\\' && !afterBackslash)
        {
            ++i;        // an escaped character: literal
            continue;
        }
        if (inBracket)
        {
            inBracket = c != ']';   // a bracket expression's characters are literal
            continue;
        }
        if (c == '[') inBracket = true;
        else if (c == '{') inBrace = true;
        else if (c == '}') inBrace = false;
        if (!afterBackslash && !(inBrace && std::isdigit(static_cast<unsigned char>(c)))) continue;
        std::size_t j = afterBackslash ? i + 1 : i;
        std::size_t value = 0;
        for (; j < keyword.size() && std::isdigit(static_cast<unsigned char>(keyword[j])); ++j)
        {
            value = std::min(value * 10 + std::size_t(keyword[j] - '0'), 10 * maxCount);
        }
        if (value > maxCount)
        {
            fail(std::string(afterBackslash ? "back-reference" : "repetition count") + " above " + std::to_string(maxCount)
                 + " (" + keyword.substr(i, std::min<std::size_t>(j - i, 20)) + ")");
        }
        i = j - 1;
    }
}

std::shared_ptr<const std::regex> compilePattern(const std::string& keyword, const SourceLocation& where)
{
    checkPatternCounts(keyword, where);
    try
    {
        return std::make_shared<const std::regex>(keyword, std::regex::ECMAScript);
    }
    catch (const std::regex_error& e)
    {
        throw FatalIOError
        (
            "Invalid regular expression in quoted keyword \"" + keyword + "\": " + e.what(),
            where,
            keyword
        );
    }
}

} // namespace

Entry::Entry(std::string keyword, TokenList tokens, SourceLocation where, bool pattern)
:
    keyword_(std::move(keyword)),
    pattern_(pattern),
    tokens_(std::move(tokens)),
    where_(std::move(where))
{
    if (pattern_) regex_ = compilePattern(keyword_, where_);
}

Entry::Entry(std::string keyword, Dictionary dict, SourceLocation where, bool pattern)
:
    keyword_(std::move(keyword)),
    pattern_(pattern),
    dict_(std::make_unique<Dictionary>(std::move(dict))),
    where_(std::move(where))
{
    if (pattern_) regex_ = compilePattern(keyword_, where_);
}

Entry::Entry(const Entry& other)
:
    keyword_(other.keyword_),
    pattern_(other.pattern_),
    regex_(other.regex_),
    tokens_(other.tokens_),
    dict_(other.dict_ ? std::make_unique<Dictionary>(*other.dict_) : nullptr),
    where_(other.where_)
{}

Entry::Entry(Entry&&) noexcept = default;
Entry& Entry::operator=(Entry&&) noexcept = default;
Entry::~Entry() = default;

Entry& Entry::operator=(const Entry& other)
{
    if (this != &other)
    {
        Entry copy(other);
        *this = std::move(copy);
    }
    return *this;
}

const Dictionary& Entry::dict() const
{
    if (!dict_) fail("Entry '" + keyword_ + "' is not a dictionary");
    return *dict_;
}

Dictionary& Entry::dict()
{
    if (!dict_) fail("Entry '" + keyword_ + "' is not a dictionary");
    return *dict_;
}

bool Entry::matches(std::string_view key) const
{
    if (!pattern_) return keyword_ == key;
    return std::regex_match(key.begin(), key.end(), *regex_);
}

void Entry::fail(const std::string& reason, std::vector<std::string> choices) const
{
    throw FatalIOError(reason, where_, keyword_, std::move(choices));
}

// * * * * * * * * * * * * * * Value conversions * * * * * * * * * * * * * * //

namespace
{

//- Reads values off an entry's tokens, failing with the entry's location.
class Cursor
{
public:
    explicit Cursor(const Entry& e) : e_(e), t_(e.tokens()) {}

    bool atEnd() const { return i_ >= t_.size(); }
    const Token* peek() const { return atEnd() ? nullptr : &t_[i_]; }

    const Token& next(const char* what)
    {
        if (atEnd())
        {
            e_.fail("Missing value for keyword '" + e_.keyword() + "': expected " + what);
        }
        return t_[i_++];
    }

    [[noreturn]] void bad(const Token& t, const std::string& what) const
    {
        throw FatalIOError
        (
            "Expected " + what + " for keyword '" + e_.keyword() + "', found '" + t.spelling() + "'",
            {e_.where().file, t.line ? t.line : e_.where().firstLine, t.line ? t.line : e_.where().lastLine},
            e_.keyword()
        );
    }

    void expect(char c, const char* what)
    {
        const Token& t = next(what);
        if (!t.isPunct(c)) bad(t, std::string("'") + c + "' in " + what);
    }

    double number()
    {
        const Token& t = next("a number");
        if (!t.isNumber()) bad(t, "a number");
        return t.number();
    }

    std::int64_t integer()
    {
        const Token& t = next("an integer");
        if (!t.isLabel()) bad(t, "an integer");
        return t.labelValue;
    }

    std::string word()
    {
        const Token& t = next("a word");
        if (!t.isWordOrString()) bad(t, "a word");
        return t.text;
    }

    Vector vector()
    {
        expect('(', "a vector (x y z)");
        Vector v;
        v.x = number();
        v.y = number();
        v.z = number();
        expect(')', "a vector (x y z)");
        return v;
    }

    DimensionSet dimensions()
    {
        expect('[', "dimensions [M L T Theta N I J]");
        DimensionSet d;
        std::size_t n = 0;
        while (peek() && !peek()->isPunct(']'))
        {
            const Token& t = next("a dimension exponent");
            if (!t.isNumber()) bad(t, "a numeric dimension exponent (unit names are not supported)");
            if (n >= 7) bad(t, "at most 7 dimension exponents");
            d.exponents[n++] = t.number();
        }
        expect(']', "dimensions");
        if (n != 5 && n != 7)
        {
            e_.fail("Dimensions of '" + e_.keyword() + "' need 5 or 7 exponents, found " + std::to_string(n));
        }
        return d;
    }

    //- Element list: "N(...)", "(...)" or "N{value}", each optionally after its type as
    //  OpenFOAM writes it ("List<word> 1(wall)"); the elements themselves say whether the type fits.
    template<class Read>
    void list(Read readOne, const char* what)
    {
        if (peek() && peek()->isWord() && peek()->text.rfind("List<", 0) == 0)
        {
            next(what);
        }
        std::int64_t n = -1;
        if (peek() && peek()->isLabel())
        {
            n = integer();
        }
        if (peek() && peek()->isPunct('{') && n >= 0)
        {
            next(what);
            const std::size_t mark = i_;
            for (std::int64_t k = 0; k < n; ++k)
            {
                i_ = mark;
                readOne();
            }
            if (n == 0) readOne();
            expect('}', what);
            return;
        }
        expect('(', what);
        std::int64_t count = 0;
        while (peek() && !peek()->isPunct(')'))
        {
            readOne();
            ++count;
        }
        expect(')', what);
        if (n >= 0 && count != n)
        {
            e_.fail
            (
                "List for keyword '" + e_.keyword() + "' declares " + std::to_string(n)
              + " elements but has " + std::to_string(count)
            );
        }
    }

    void finish()
    {
        if (!atEnd())
        {
            const Token& t = t_[i_];
            const int first = e_.where().firstLine;
            const bool laterLine = first > 0 && t.line > first;
            throw FatalIOError
            (
                "Unexpected '" + t.spelling() + "' after the value of keyword '" + e_.keyword() + "'"
              + (laterLine ? " (missing ';' at the end of line " + std::to_string(first) + "?)" : std::string()),
                {e_.where().file, laterLine ? first : t.line, t.line},
                e_.keyword()
            );
        }
    }

private:
    const Entry& e_;
    const TokenList& t_;
    std::size_t i_ = 0;
};

bool parseBool(const Entry& e, const std::string& w)
{
    static const std::vector<std::string> yes{"on", "yes", "true", "y", "t"};
    static const std::vector<std::string> no{"off", "no", "false", "n", "f", "none"};
    if (std::find(yes.begin(), yes.end(), w) != yes.end()) return true;
    if (std::find(no.begin(), no.end(), w) != no.end()) return false;
    e.fail
    (
        "Expected a switch for keyword '" + e.keyword() + "', found '" + w + "'",
        {"on", "off", "yes", "no", "true", "false"}
    );
}

} // namespace

template<> bool Entry::get<bool>() const
{
    Cursor c(*this);
    bool v;
    const Token& t = c.next("a switch");
    if (t.isLabel() && (t.labelValue == 0 || t.labelValue == 1)) v = t.labelValue == 1;
    else if (t.isWordOrString()) v = parseBool(*this, t.text);
    else c.bad(t, "a switch (on/off, yes/no, true/false)");
    c.finish();
    return v;
}

template<> std::int64_t Entry::get<std::int64_t>() const
{
    Cursor c(*this);
    const auto v = c.integer();
    c.finish();
    return v;
}

template<> int Entry::get<int>() const
{
    const auto v = get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
        fail("Integer for keyword '" + keyword_ + "' is out of range");
    }
    return int(v);
}

template<> double Entry::get<double>() const
{
    Cursor c(*this);
    const double v = c.number();
    c.finish();
    return v;
}

template<> std::string Entry::get<std::string>() const
{
    Cursor c(*this);
    std::string v = c.word();
    c.finish();
    return v;
}

template<> Vector Entry::get<Vector>() const
{
    Cursor c(*this);
    const Vector v = c.vector();
    c.finish();
    return v;
}

template<> DimensionSet Entry::get<DimensionSet>() const
{
    Cursor c(*this);
    const DimensionSet d = c.dimensions();
    c.finish();
    return d;
}

template<> std::vector<double> Entry::get<std::vector<double>>() const
{
    Cursor c(*this);
    std::vector<double> v;
    if (!tokens_.empty() && tokens_[0].type == Token::Type::Compound)
    {
        const auto& cl = *tokens_[0].compound;
        if (cl.nComponents != 1 || cl.isLabel) fail("Expected a list of scalars for keyword '" + keyword_ + "'");
        return cl.scalars;
    }
    c.list([&] { v.push_back(c.number()); }, "a list of numbers");
    c.finish();
    return v;
}

template<> std::vector<std::int64_t> Entry::get<std::vector<std::int64_t>>() const
{
    Cursor c(*this);
    std::vector<std::int64_t> v;
    c.list([&] { v.push_back(c.integer()); }, "a list of integers");
    c.finish();
    return v;
}

template<> std::vector<std::string> Entry::get<std::vector<std::string>>() const
{
    Cursor c(*this);
    std::vector<std::string> v;
    c.list([&] { v.push_back(c.word()); }, "a list of words");
    c.finish();
    return v;
}

template<> std::vector<Vector> Entry::get<std::vector<Vector>>() const
{
    Cursor c(*this);
    std::vector<Vector> v;
    c.list([&] { v.push_back(c.vector()); }, "a list of vectors");
    c.finish();
    return v;
}

namespace
{

template<class Type, class ReadValue>
Dimensioned<Type> readDimensioned(const Entry& e, Cursor& c, ReadValue readValue)
{
    Dimensioned<Type> d;
    d.name = e.keyword();
    // Forms: "value", "[dims] value", "name [dims] value".
    if (c.peek() && c.peek()->isWord())
    {
        d.name = c.word();
    }
    if (c.peek() && c.peek()->isPunct('['))
    {
        d.dimensions = c.dimensions();
    }
    d.value = readValue();
    c.finish();
    return d;
}

} // namespace

template<> Dimensioned<double> Entry::get<Dimensioned<double>>() const
{
    Cursor c(*this);
    return readDimensioned<double>(*this, c, [&] { return c.number(); });
}

template<> Dimensioned<Vector> Entry::get<Dimensioned<Vector>>() const
{
    Cursor c(*this);
    return readDimensioned<Vector>(*this, c, [&] { return c.vector(); });
}

// * * * * * * * * * * * * * * * * Tokens of values  * * * * * * * * * * * * //

TokenList toTokens(bool value) { return {Token::word(value ? "true" : "false")}; }
TokenList toTokens(int value) { return {Token::integer(value)}; }
TokenList toTokens(long value) { return {Token::integer(value)}; }
TokenList toTokens(long long value) { return {Token::integer(value)}; }
TokenList toTokens(double value) { return {Token::floating(value)}; }
TokenList toTokens(const std::string& word) { return {Token::word(word)}; }
TokenList toTokens(const char* word) { return {Token::word(word)}; }

TokenList toTokens(const Vector& v)
{
    return
    {
        Token::punctuation('('), Token::floating(v.x), Token::floating(v.y),
        Token::floating(v.z), Token::punctuation(')')
    };
}

TokenList toTokens(const DimensionSet& d)
{
    TokenList t{Token::punctuation('[')};
    for (double e : d.exponents)
    {
        if (e == double(std::int64_t(e))) t.push_back(Token::integer(std::int64_t(e)));
        else t.push_back(Token::floating(e));
    }
    t.push_back(Token::punctuation(']'));
    return t;
}

TokenList toTokens(const std::vector<std::string>& words)
{
    TokenList t{Token::integer(std::int64_t(words.size())), Token::punctuation('(')};
    for (const auto& w : words) t.push_back(Token::word(w));
    t.push_back(Token::punctuation(')'));
    return t;
}

TokenList toTokens(const std::vector<double>& values)
{
    TokenList t{Token::integer(std::int64_t(values.size())), Token::punctuation('(')};
    for (double v : values) t.push_back(Token::floating(v));
    t.push_back(Token::punctuation(')'));
    return t;
}

// * * * * * * * * * * * * * * * * Dictionary * * * * * * * * * * * * * * * //

Dictionary::Dictionary(std::string name, SourceLocation where)
:
    name_(std::move(name)),
    where_(std::move(where))
{}

Dictionary::Dictionary(const Dictionary& other)
:
    name_(other.name_),
    where_(other.where_),
    parent_(nullptr),
    entries_(other.entries_)
{
    reparentChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
:
    name_(std::move(other.name_)),
    where_(std::move(other.where_)),
    parent_(nullptr),
    entries_(std::move(other.entries_))
{
    reparentChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        Dictionary copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    name_ = std::move(other.name_);
    where_ = std::move(other.where_);
    entries_ = std::move(other.entries_);
    reparentChildren();
    return *this;
}

void Dictionary::reparentChildren()
{
    for (auto& e : entries_)
    {
        if (e.dict_) e.dict_->parent_ = this;
    }
}

const Dictionary& Dictionary::topDict() const
{
    const Dictionary* d = this;
    while (d->parent_) d = d->parent_;
    return *d;
}

std::vector<std::string> Dictionary::keywords() const
{
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const auto& e : entries_) k.push_back(e.keyword());
    return k;
}

const Entry* Dictionary::find(std::string_view key) const
{
    for (const auto& e : entries_)
    {
        if (!e.isPattern() && e.keyword() == key) return &e;
    }
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    {
        if (it->isPattern() && it->matches(key)) return &*it;
    }
    return nullptr;
}

Entry* Dictionary::find(std::string_view key)
{
    return const_cast<Entry*>(static_cast<const Dictionary&>(*this).find(key));
}

const Entry* Dictionary::findInScope(std::string_view key) const
{
    for (const Dictionary* d = this; d; d = d->parent_)
    {
        if (const Entry* e = d->find(key)) return e;
    }
    return nullptr;
}

bool Dictionary::isDict(std::string_view key) const
{
    const Entry* e = find(key);
    return e && e->isDict();
}

void Dictionary::fail(const std::string& reason, std::string keyword, std::vector<std::string> choices) const
{
    throw FatalIOError(reason, where_, std::move(keyword), std::move(choices));
}

namespace
{

//- Optimal string alignment distance (insertions, deletions, substitutions and swaps of
//  neighbours each cost 1), ignoring case: how far a misspelt keyword is from the one meant.
std::size_t spellingDistance(std::string_view a, std::string_view b)
{
    auto lower = [](char c) { return char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); };
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
            {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

} // namespace

const Entry& Dictionary::lookupEntry(std::string_view key) const
{
    const Entry* e = find(key);
    if (!e)
    {
        // A keyword of this dictionary spelt nearly like the one asked for is most likely
        // it, misspelt: name it and its line.
        std::string hint;
        const std::size_t tolerance = key.size() <= 2 ? 0 : key.size() <= 5 ? 1 : 2;
        std::size_t best = tolerance + 1;
        for (const Entry& other : entries_)
        {
            const std::size_t dist = spellingDistance(key, other.keyword());
            if (dist >= best) continue;   // (0: the same word in another case)
            best = dist;
            hint = "; did you mean '" + other.keyword() + "'"
                 + (other.where().firstLine > 0 ? " (line " + std::to_string(other.where().firstLine) + ")" : "")
                 + "?";
        }
        fail
        (
            "Keyword '" + std::string(key) + "' is undefined in dictionary '"
          + (name_.empty() ? where_.file : name_) + "'" + hint,
            std::string(key)
        );
    }
    return *e;
}

const Dictionary& Dictionary::subDict(std::string_view key) const
{
    const Entry& e = lookupEntry(key);
    if (!e.isDict())
    {
        e.fail("Entry '" + std::string(key) + "' in '" + name_ + "' is not a dictionary (expected '{')");
    }
    return e.dict();
}

Dictionary& Dictionary::subDict(std::string_view key)
{
    return const_cast<Dictionary&>(static_cast<const Dictionary&>(*this).subDict(key));
}

const Dictionary* Dictionary::findDict(std::string_view key) const
{
    const Entry* e = find(key);
    return e && e->isDict() ? &e->dict() : nullptr;
}

Dictionary Dictionary::subOrEmptyDict(std::string_view key) const
{
    if (found(key)) return subDict(key);
    Dictionary d(name_ + '.' + std::string(key), where_);
    return d;
}

std::string Dictionary::getChoice(std::string_view key, const std::vector<std::string>& choices) const
{
    const Entry& e = lookupEntry(key);
    const std::string w = e.get<std::string>();
    if (std::find(choices.begin(), choices.end(), w) == choices.end())
    {
        e.fail("Unknown " + std::string(key) + " \"" + w + "\"", choices);
    }
    return w;
}

std::string Dictionary::getChoiceOrDefault
(
    std::string_view key,
    const std::vector<std::string>& choices,
    const std::string& deflt
) const
{
    return found(key) ? getChoice(key, choices) : deflt;
}

Entry* Dictionary::sameKeyword(const Entry& entry)
{
    for (auto& e : entries_)
    {
        if (e.keyword() == entry.keyword() && e.isPattern() == entry.isPattern()) return &e;
    }
    return nullptr;
}

Entry& Dictionary::add(Entry entry, bool merge)
{
    if (Entry* e = sameKeyword(entry))
    {
        if (merge && e->isDict() && entry.isDict())
        {
            e->dict().merge(entry.dict());
            e->where_ = entry.where_;
        }
        else
        {
            *e = std::move(entry);
            if (e->dict_) e->dict_->parent_ = this;
        }
        return *e;
    }
    entries_.push_back(std::move(entry));
    Entry& added = entries_.back();
    if (added.dict_) added.dict_->parent_ = this;
    return added;
}

Dictionary& Dictionary::setSubDict(const std::string& key, Dictionary dict)
{
    if (dict.name().empty()) dict.setName(name_.empty() ? key : name_ + '.' + key);
    return add(Entry(key, std::move(dict), {}), false).dict();
}

bool Dictionary::remove(std::string_view key)
{
    const auto before = entries_.size();
    entries_.erase
    (
        std::remove_if
        (
            entries_.begin(), entries_.end(),
            [&](const Entry& e) { return e.keyword() == key; }
        ),
        entries_.end()
    );
    return entries_.size() != before;
}

void Dictionary::merge(const Dictionary& other)
{
    for (const auto& e : other.entries_)
    {
        // Sub-dictionaries merge in place: each entry of `other` is copied once, where it
        // lands (copying it before recursing copied deep dictionaries once per level).
        Entry* mine = sameKeyword(e);
        if (mine && mine->isDict() && e.isDict())
        {
            mine->dict().merge(e.dict());
            mine->where_ = e.where_;
        }
        else
        {
            add(e, false);
        }
    }
}

// * * * * * * * * * * * * * * * * * Writing  * * * * * * * * * * * * * * * //

namespace
{

constexpr int keywordWidth = 16;   // OpenFOAM's entryIndentation

void indent(std::ostream& os, int level)
{
    for (int i = 0; i < level; ++i) os << "    ";
}

void writeCompound(std::ostream& os, const CompoundList& cl, const WriteOptions& opts)
{
    const std::size_t n = cl.size();
    const int nc = cl.nComponents;
    os << cl.typeName << ' ';
    if (opts.format.binary)
    {
        os << '\n' << n << '\n' << '(';
        if (cl.isLabel)
        {
            for (auto v : cl.labels)
            {
                if (cl.typeName == "List<bool>")
                {
                    const char b = v ? 1 : 0;
                    os.write(&b, 1);
                }
                else if (opts.format.labelBytes == 4)
                {
                    const auto l = std::int32_t(v);
                    os.write(reinterpret_cast<const char*>(&l), 4);
                }
                else
                {
                    os.write(reinterpret_cast<const char*>(&v), 8);
                }
            }
        }
        else
        {
            os.write(reinterpret_cast<const char*>(cl.scalars.data()), std::streamsize(cl.scalars.size() * 8));
        }
        os << ')';
        return;
    }
    auto element = [&](std::size_t i)
    {
        if (cl.isLabel)
        {
            os << cl.labels[i];
            return;
        }
        if (nc > 1) os << '(';
        for (int c = 0; c < nc; ++c)
        {
            if (c) os << ' ';
            os << formatScalar(cl.scalars[i * std::size_t(nc) + std::size_t(c)], opts.precision);
        }
        if (nc > 1) os << ')';
    };
    if (n <= 10 && nc == 1)
    {
        os << n << '(';
        for (std::size_t i = 0; i < n; ++i)
        {
            if (i) os << ' ';
            element(i);
        }
        os << ')';
        return;
    }
    os << '\n' << n << "\n(\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        element(i);
        os << '\n';
    }
    os << ")\n";
}

} // namespace

void writeTokens(std::ostream& os, const TokenList& tokens, const WriteOptions& opts)
{
    for (std::size_t i = 0; i < tokens.size(); ++i)
    {
        const Token& t = tokens[i];
        if (i > 0)
        {
            const Token& prev = tokens[i - 1];
            const bool noSpace =
                prev.isPunct('(') || prev.isPunct('[')
             || t.isPunct(')') || t.isPunct(']')
             || (prev.isLabel() && (t.isPunct('(') || t.isPunct('{')))
             || prev.isPunct('{') || t.isPunct('}');
            if (!noSpace) os << ' ';
        }
        if (t.type == Token::Type::Compound) writeCompound(os, *t.compound, opts);
        else os << t.spelling(opts.precision);
    }
}

void Dictionary::write(std::ostream& os, const WriteOptions& opts, int indentLevel) const
{
    for (const auto& e : entries_)
    {
        indent(os, indentLevel);
        const std::string kw = e.isPattern() ? quoted(e.keyword()) : e.keyword();
        os << kw;
        if (e.isDict())
        {
            os << '\n';
            indent(os, indentLevel);
            os << "{\n";
            e.dict().write(os, opts, indentLevel + 1);
            indent(os, indentLevel);
            os << "}\n";
            if (indentLevel == 0) os << '\n';
            continue;
        }
        if (!e.tokens().empty())
        {
            const int pad = std::max(1, keywordWidth - int(kw.size()));
            os << std::string(std::size_t(pad), ' ');
            writeTokens(os, e.tokens(), opts);
        }
        os << ";\n";
    }
}

} // namespace aqua
