/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::checkedDict

Description
    The one way the project reads a dictionary (constant/demProperties and
    its contact sub-dictionary, constant/couplingProperties and the model
    coefficient dictionaries, system/seedParticlesDict and its
    sub-dictionaries, the particles file): every read declares its keyword,
    its kind and its valid range, and checkUnknown() then refuses any other
    keyword with the list of the valid ones (a typo would otherwise fall
    back to a default in silence).

    - a number is one finite number token in its range;
    - an integer refuses a non-integer (nSubsteps 100.9) instead of
      truncating it;
    - a vector is ( x y z ), three finite numbers, none beyond its bound;
    - a switch is true/false/on/off/yes/no;
    - a choice is one of its words;
    - a keyword given twice is refused: checkDuplicates(file) scans the
      file, scope by scope, before it is read (OpenFOAM's own parser keeps
      the last in silence and resets any input mode per dictionary).
    Every error names the file, the keyword, the value and the valid range.

    Header only: seedParticles and the coupling library share it.

\*---------------------------------------------------------------------------*/

#ifndef slurryCheckedDict_H
#define slurryCheckedDict_H

#include "dictionary.H"
#include "entry.H"
#include "error.H"
#include "Switch.H"
#include "wordList.H"
#include "DynamicList.H"
#include "HashSet.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "OStringStream.H"
#include "vector.H"
#include "stringOps.H"

#include <cmath>
#include <limits>

namespace Foam
{
namespace slurry
{

//- The scan of checkDuplicates: one file's tokens, scope by scope; a file
//  it includes (#include, #includeIfPresent) is scanned in scopes of its
//  own (a key there that the including file gives too is an override, as
//  the tutorials' shortRun sets endTime again: legal)
inline void scanDuplicates
(
    const fileName& file, DynamicList<wordHashSet>& scopes, word& duplicate,
    label& line, fileName& where, const label nesting
)
{
    if (!isFile(file) || nesting > 10) return;
    IFstream is(file);
    bool expectKey = true, firstValue = false;
    label depth = 0;
    token t;
    while (is.good() && duplicate.empty())
    {
        is.read(t);
        if (!t.good()) break;
        if (expectKey)
        {
            if (t.isPunctuation() && t.pToken() == token::END_BLOCK)
            {
                if (scopes.size() > 1) scopes.remove();
                continue;
            }
            if (t.isWord() || t.isString())
            {
                const word key(t.isWord() ? t.wordToken() : word::validate(t.stringToken()));
                if (key.size() && key[0] == '#')
                {
                    is.read(t);  // a directive and its argument
                    if ((key == "#include" || key == "#includeIfPresent") && t.isString())
                    {
                        fileName inc(stringOps::expand(t.stringToken(), true));
                        if (!inc.isAbsolute()) inc = file.path()/inc;
                        DynamicList<wordHashSet> own(1);
                        own.append(wordHashSet());
                        scanDuplicates(inc, own, duplicate, line, where, nesting + 1);
                    }
                    continue;
                }
                if (!scopes.last().insert(key))
                {
                    duplicate = key;
                    line = is.lineNumber();
                    where = file;
                    break;
                }
                expectKey = false;
                firstValue = true;
                depth = 0;
            }
            continue;
        }
        if (t.isPunctuation())
        {
            const token::punctuationToken c = t.pToken();
            if (firstValue && c == token::BEGIN_BLOCK)
            {
                scopes.append(wordHashSet());
                expectKey = true;
                continue;
            }
            if (c == token::BEGIN_LIST || c == token::BEGIN_BLOCK || c == token::BEGIN_SQR) ++depth;
            if (c == token::END_LIST || c == token::END_BLOCK || c == token::END_SQR) --depth;
            if (c == token::END_STATEMENT && depth <= 0) expectKey = true;
        }
        firstValue = false;
    }
}


//- Refuse a keyword given twice in one dictionary level of a file
//  (OpenFOAM's parser lets the last one win in silence, and resets any
//  global input mode at every top-level dictionary): a scan of the file's
//  tokens, scope by scope, and of each file it includes. A missing or
//  unreadable file is left to the reader.
inline void checkDuplicates(const fileName& file)
{
    if (!isFile(file)) return;
    word duplicate;
    label line = 0;
    fileName where(file);
    const bool threw = FatalIOError.throwExceptions();
    const bool threwF = FatalError.throwExceptions();
    try
    {
        DynamicList<wordHashSet> scopes(1);
        scopes.append(wordHashSet());
        scanDuplicates(file, scopes, duplicate, line, where, 0);
    }
    catch (const Foam::error&)
    {
        // not parseable: the reader reports it
    }
    FatalIOError.throwExceptions(threw);
    FatalError.throwExceptions(threwF);
    if (duplicate.size())
    {
        const std::string in(where != file ? " of " + where : std::string());
        FatalErrorInFunction
            << "duplicate entry: " << duplicate << " is given twice in " << file
            << (where != file ? " (in a file it includes)" : "")
            << " (the second near line " << line << in.c_str() << "): OpenFOAM would use"
            << " the last one in silence; keep one" << exit(FatalError);
    }
}


//- A range [lo, hi], either end open; hi >= GREAT prints as inf
struct validRange
{
    scalar lo;
    scalar hi;
    bool loOpen;
    bool hiOpen;

    bool contains(const scalar x) const
    {
        return (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
    }

    string text() const
    {
        OStringStream os;
        os  << (loOpen ? "(" : "[") << lo << ", ";
        if (hi >= GREAT) { os << "inf)"; }
        else { os << hi << (hiOpen ? ")" : "]"); }
        return os.str();
    }
};


class checkedDict
{
    const dictionary& dict_;
    DynamicList<word> known_;

    static string whatText(const char* what)
    {
        return what && what[0] ? string(" (") + what + ")" : string();
    }

    //- The value tokens of a keyword, which must be a plain entry
    const ITstream& tokens(const word& key) const
    {
        const entry* e = dict_.findEntry(key, keyType::LITERAL);
        if (e->isDict())
        {
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " in " << dict_.name()
                << " is a dictionary; a value is expected" << exit(FatalIOError);
        }
        return e->stream();
    }

    //- One number token, finite, or a stop naming what was found
    scalar oneNumber(const word& key, const string& valid) const
    {
        const ITstream& is = tokens(key);
        if (is.size() != 1 || !is[0].isNumber() || !std::isfinite(is[0].number()))
        {
            OStringStream found;
            forAll(is, i) found << (i ? " " : "") << is[i];
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " = " << found.str().c_str()
                << " in " << dict_.name() << " is not one finite number; valid "
                << valid.c_str() << exit(FatalIOError);
        }
        return is[0].number();
    }

    void checkRange
    (
        const word& key, const scalar v, const validRange& r, const char* what
    ) const
    {
        if (!r.contains(v))
        {
            // An open end printed as inf is GREAT: say so when beyond it
            // (1e300 refused as outside [0, inf) would read as a bug)
            OStringStream beyond;
            if (r.hi >= GREAT && v > r.hi) beyond << " (at most " << r.hi << ")";
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " = " << v << " is out of range: valid "
                << r.text().c_str() << beyond.str().c_str() << whatText(what).c_str()
                << " in " << dict_.name() << exit(FatalIOError);
        }
    }


    //- A required keyword is missing: a misspelling of it among the
    //  keywords given is named as the unknown keyword it is
    void missing(const word& key, const string& valid) const
    {
        for (const word& given : dict_.toc())
        {
            if (!known_.found(given) && distance(given, key) <= 2)
            {
                wordList validKeys(known_);
                if (!validKeys.found(key)) validKeys.append(key);
                FatalIOErrorInFunction(dict_)
                    << "unknown keyword " << given << " in " << dict_.name()
                    << " (misspelt " << key << "? it is missing); valid keywords: "
                    << validKeys << " and the others of this dictionary" << exit(FatalIOError);
            }
        }
        FatalIOErrorInFunction(dict_)
            << "missing keyword " << key << " in " << dict_.name() << "; valid "
            << valid.c_str() << exit(FatalIOError);
    }


public:

    //- Edit distance of two keywords or file names (typos: a letter
    //  added, dropped, swapped or changed)
    static label distance(const word& a, const word& b)
    {
        List<label> prev(b.size() + 1), cur(b.size() + 1);
        forAll(prev, j) prev[j] = j;
        for (size_t i = 1; i <= a.size(); ++i)
        {
            cur[0] = i;
            for (size_t j = 1; j <= b.size(); ++j)
            {
                cur[j] = min(min(prev[j] + 1, cur[j - 1] + 1), prev[j - 1] + label(a[i-1] != b[j-1]));
            }
            prev = cur;
        }
        return prev[b.size()];
    }

    explicit checkedDict(const dictionary& dict)
    :
        dict_(dict)
    {
        allow("FoamFile");
    }

    const dictionary& dict() const { return dict_; }

    bool found(const word& key) const
    {
        return dict_.found(key, keyType::LITERAL);
    }

    //- A keyword read elsewhere (declared valid here)
    void allow(const word& key)
    {
        if (!known_.found(key)) known_.append(key);
    }

    //- An optional number in a range
    scalar number
    (
        const word& key, const scalar deflt, const validRange& r,
        const char* what = ""
    )
    {
        allow(key);
        if (!found(key)) return deflt;
        const scalar v = oneNumber(key, r.text() + whatText(what));
        checkRange(key, v, r, what);
        return v;
    }

    //- A number that must be given
    scalar requiredNumber(const word& key, const validRange& r, const char* what = "")
    {
        allow(key);
        if (!found(key))
        {
            missing(key, r.text() + whatText(what));
        }
        return number(key, 0, r, what);
    }

    //- An optional integer in [lo, hi]: a non-integer is refused
    label integer
    (
        const word& key, const label deflt, const label lo, const label hi,
        const char* what = ""
    )
    {
        allow(key);
        if (!found(key)) return deflt;
        OStringStream valid;
        valid << "integers in [" << lo << ", " << hi << "]" << whatText(what).c_str();
        const scalar v = oneNumber(key, valid.str());
        if (v != std::floor(v) || v < lo || v > hi)
        {
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " = " << v << " in " << dict_.name()
                << (v != std::floor(v) ? " is not an integer" : " is out of range")
                << "; valid " << valid.str().c_str() << exit(FatalIOError);
        }
        return label(v);
    }

    //- An optional switch
    bool onOff(const word& key, const bool deflt, const char* what = "")
    {
        allow(key);
        if (!found(key)) return deflt;
        const ITstream& is = tokens(key);
        if (is.size() == 1 && is[0].isWord())
        {
            const Switch sw(is[0].wordToken(), true);
            if (sw.valid()) return bool(sw);
        }
        if (is.size() == 1 && is[0].isBool()) return is[0].boolToken();
        // (OpenFOAM writes a bool as 0 or 1)
        if (is.size() == 1 && is[0].isLabel() && (is[0].labelToken() == 0 || is[0].labelToken() == 1))
        {
            return is[0].labelToken() == 1;
        }
        OStringStream found;
        forAll(is, i) found << (i ? " " : "") << is[i];
        FatalIOErrorInFunction(dict_)
            << "keyword " << key << " = " << found.str().c_str() << " in "
            << dict_.name() << " is not a switch; valid: true false on off yes no 1 0"
            << whatText(what).c_str() << exit(FatalIOError);
        return deflt;
    }

    //- An optional word out of a list of choices
    word choice(const word& key, const word& deflt, const wordList& choices)
    {
        allow(key);
        if (!found(key)) return deflt;
        const ITstream& is = tokens(key);
        if (is.size() == 1 && is[0].isWord() && choices.found(is[0].wordToken()))
        {
            return is[0].wordToken();
        }
        OStringStream found;
        forAll(is, i) found << (i ? " " : "") << is[i];
        FatalIOErrorInFunction(dict_)
            << "keyword " << key << " = " << found.str().c_str()
            << " is not a valid choice in " << dict_.name() << "; valid: "
            << choices << exit(FatalIOError);
        return deflt;
    }

    //- An optional word, any
    word anyWord(const word& key, const word& deflt)
    {
        allow(key);
        if (!found(key)) return deflt;
        const ITstream& is = tokens(key);
        if (is.size() != 1 || !is[0].isWord())
        {
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " in " << dict_.name()
                << " must be one word" << exit(FatalIOError);
        }
        return is[0].wordToken();
    }

    //- An optional vector, finite, no component beyond maxMag
    vector vectorValue
    (
        const word& key, const vector& deflt, const scalar maxMag,
        const char* what = ""
    )
    {
        allow(key);
        if (!found(key)) return deflt;
        // ( x y z ): three number tokens (a word, nan, two or four
        // components would stop in OpenFOAM's reader naming no range)
        const ITstream& is = tokens(key);
        const bool shaped = is.size() == 5 && is[0].isPunctuation()
            && is[0].pToken() == token::BEGIN_LIST && is[4].isPunctuation()
            && is[4].pToken() == token::END_LIST
            && is[1].isNumber() && is[2].isNumber() && is[3].isNumber();
        if (!shaped)
        {
            OStringStream found;
            forAll(is, i) found << (i ? " " : "") << is[i];
            FatalIOErrorInFunction(dict_)
                << "keyword " << key << " = " << found.str().c_str() << " in " << dict_.name()
                << " is not one vector of three finite numbers (x y z); valid components in ["
                << -maxMag << ", " << maxMag << "]" << whatText(what).c_str()
                << exit(FatalIOError);
        }
        const vector v(is[1].number(), is[2].number(), is[3].number());
        for (direction k = 0; k < vector::nComponents; ++k)
        {
            if (!std::isfinite(v[k]) || mag(v[k]) > maxMag)
            {
                FatalIOErrorInFunction(dict_)
                    << "keyword " << key << " = " << v << " in " << dict_.name()
                    << " is out of range: valid components in [" << -maxMag << ", "
                    << maxMag << "]" << whatText(what).c_str() << exit(FatalIOError);
            }
        }
        return v;
    }

    //- A sub-dictionary that must be given
    const dictionary& subDict(const word& key, const char* what = "")
    {
        allow(key);
        const entry* e = dict_.findEntry(key, keyType::LITERAL);
        if (!e || !e->isDict())
        {
            FatalIOErrorInFunction(dict_)
                << (e ? "keyword " : "missing sub-dictionary ") << key
                << (e ? " is not a sub-dictionary" : "") << " in " << dict_.name()
                << whatText(what).c_str() << "; give " << key << " { ... }"
                << exit(FatalIOError);
        }
        return e->dict();
    }

    //- An optional sub-dictionary (an empty one when absent)
    const dictionary& optionalSubDict(const word& key)
    {
        static const dictionary empty;
        allow(key);
        if (!found(key)) return empty;
        return subDict(key);
    }

    //- The keywords declared so far
    const DynamicList<word>& known() const { return known_; }

    //- Refuse every keyword not declared
    void checkUnknown(const char* hint = "") const
    {
        for (const word& key : dict_.toc())
        {
            if (!known_.found(key))
            {
                wordList valid(known_);
                FatalIOErrorInFunction(dict_)
                    << "unknown keyword " << key << " in " << dict_.name()
                    << "; valid keywords: " << valid << hint << exit(FatalIOError);
            }
        }
    }
};

//- The <modelType>Coeffs sub-dictionary of a run-time selected model (an
//  empty one, so named, when not given); an entry of that name that is not
//  a dictionary stops
inline dictionary modelCoeffs(const dictionary& parent, const word& modelType)
{
    const word key(modelType + "Coeffs");
    if (parent.found(key) && !parent.isDict(key))
    {
        FatalIOErrorInFunction(parent)
            << "keyword " << key << " in " << parent.name()
            << " is not a sub-dictionary; give " << key << " { ... }"
            << exit(FatalIOError);
    }
    dictionary coeffs(parent.subOrEmptyDict(key));
    coeffs.name() = parent.name() + "." + key;
    return coeffs;
}


} // End namespace slurry
} // End namespace Foam

#endif
