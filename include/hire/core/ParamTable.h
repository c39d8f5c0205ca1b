#ifndef HIRE_CORE_PARAM_TABLE_H
#define HIRE_CORE_PARAM_TABLE_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hire/core/Types.h"

namespace hire
{
    /// A closed, open or half-open interval of accepted values.
    struct ParamRange
    {
        double lo{0.0};
        double hi{0.0};
        bool loOpen{false};
        bool hiOpen{false};

        static ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }
        static ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
        static ParamRange openClosed(double lo, double hi) { return {lo, hi, true, false}; }

        bool contains(double v) const
        {
            return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
        }
        /// "[lo, hi]", "(lo, hi]", ... with the shortest numbers that read back exactly.
        std::string text() const;
    };

    inline std::string ParamRange::text() const
    {
        return std::string(loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
               (hiOpen ? ")" : "]");
    }

    /// What kind of value a parameter holds (how it is parsed and written).
    enum class ParamKind
    {
        Real,     ///< a finite number in range
        Integer,  ///< a whole number in range
        Bool,     ///< true or false
        Vec3,     ///< three finite numbers "x, y, z", each in range
        Choice,   ///< one of a list of names
        Text      ///< any string
    };

    /**
     * One declared parameter of a parameters struct T: the one place that states its key (the
     * name in configuration files), the C++ field it binds, its allowed values and its meaning.
     * validate() functions check the ranges through ParamTable::check; configuration readers set
     * values from text through set(), which refuses bad text or values naming the key and range.
     */
    template <typename T>
    struct ParamEntry
    {
        std::string key;    ///< snake_case name in configuration files
        std::string field;  ///< C++ name used in validate() messages, e.g. "MapParams::resolution"
        std::string doc;    ///< one-line meaning, with the unit
        ParamKind kind{ParamKind::Real};
        ParamRange range;                           ///< Real, Integer, Vec3 (each component)
        std::vector<std::string> choices;           ///< Choice
        std::function<std::string(const T &)> get;  ///< the value as text (Vec3: "x, y, z")
        /// Parses text into the field; throws InvalidInput("<what> must be ..., got '<text>'").
        std::function<void(T &, const std::string &text, const std::string &what)> set;
        /// Throws InvalidInput("<what> must be in <range>, got <value>") when out of range.
        std::function<void(const T &, const std::string &what)> check;

        /// The accepted values as text: a range, "true or false", "occupied or free", ...
        std::string allowed() const
        {
            switch (kind)
            {
                case ParamKind::Bool:
                    return "true or false";
                case ParamKind::Choice:
                {
                    std::string s;
                    for (std::size_t i = 0; i < choices.size(); ++i)
                        s += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
                    return s;
                }
                case ParamKind::Vec3:
                    return "3 numbers, each in " + range.text();
                case ParamKind::Integer:
                    return "an integer in " + range.text();
                case ParamKind::Text:
                    return "a string";
                default:
                    return range.text();
            }
        }
    };

    namespace param_detail
    {
        inline bool parseNumber(const std::string &text, double &v)
        {
            const char *begin = text.c_str();
            char *end = nullptr;
            v = std::strtod(begin, &end);
            if (end == begin)
                return false;
            while (*end == ' ')
                ++end;
            return *end == '\0' && std::isfinite(v);
        }

        [[noreturn]] inline void refuse(const std::string &what, const std::string &allowed,
                                        const std::string &got)
        {
            throw InvalidInput(what + " must be " + allowed + ", got " + got);
        }

        inline void checkRange(double v, const ParamRange &r, const std::string &what,
                               const std::string &prefix = "in ")
        {
            if (!r.contains(v))
                refuse(what, prefix + r.text(), formatNumber(v));
        }
    }  // namespace param_detail

    /// The declared parameters of a struct T, in declaration order (see ParamEntry).
    template <typename T>
    class ParamTable
    {
    public:
        using Entry = ParamEntry<T>;

        ParamTable &real(const std::string &key, double T::*m, ParamRange range,
                         const std::string &field, const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Real, range);
            e.get = [m](const T &t) { return formatNumber(t.*m); };
            e.set = [m, range](T &t, const std::string &text, const std::string &what)
            {
                double v;
                if (!param_detail::parseNumber(text, v))
                    param_detail::refuse(what, "a number in " + range.text(), "'" + text + "'");
                param_detail::checkRange(v, range, what);
                t.*m = v;
            };
            e.check = [m, range](const T &t, const std::string &what)
            { param_detail::checkRange(t.*m, range, what); };
            entries_.push_back(std::move(e));
            return *this;
        }

        /// Any integral field (int, std::size_t, std::uint64_t); the range is checked in double.
        template <typename I>
        ParamTable &integer(const std::string &key, I T::*m, ParamRange range,
                            const std::string &field, const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Integer, range);
            e.get = [m](const T &t) { return std::to_string(t.*m); };
            e.set = [m, range](T &t, const std::string &text, const std::string &what)
            {
                const std::string allowed = "an integer in " + range.text();
                double v;
                if (!param_detail::parseNumber(text, v) || v != std::floor(v) ||
                    text.find_first_of(".eE") != std::string::npos)
                    param_detail::refuse(what, allowed, "'" + text + "'");
                param_detail::checkRange(v, range, what, "an integer in ");
                t.*m = I(std::strtoull(text.c_str(), nullptr, 10));
                if (v < 0)
                    t.*m = I(std::strtoll(text.c_str(), nullptr, 10));
            };
            e.check = [m, range](const T &t, const std::string &what)
            { param_detail::checkRange(double(t.*m), range, what); };
            entries_.push_back(std::move(e));
            return *this;
        }

        ParamTable &flag(const std::string &key, bool T::*m, const std::string &field,
                         const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Bool, ParamRange::closed(0, 1));
            e.get = [m](const T &t) { return std::string(t.*m ? "true" : "false"); };
            e.set = [m](T &t, const std::string &text, const std::string &what)
            {
                if (text == "true" || text == "True" || text == "TRUE")
                    t.*m = true;
                else if (text == "false" || text == "False" || text == "FALSE")
                    t.*m = false;
                else
                    param_detail::refuse(what, "true or false", "'" + text + "'");
            };
            e.check = [](const T &, const std::string &) {};
            entries_.push_back(std::move(e));
            return *this;
        }

        ParamTable &vec3(const std::string &key, Vec3 T::*m, ParamRange range,
                         const std::string &field, const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Vec3, range);
            e.get = [m](const T &t)
            {
                const Vec3 &v = t.*m;
                return formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " +
                       formatNumber(v.z());
            };
            e.set = [m, range](T &t, const std::string &text, const std::string &what)
            {
                Vec3 v;
                std::size_t pos = 0;
                for (int i = 0; i < 3; ++i)
                {
                    const std::size_t comma = i < 2 ? text.find(',', pos) : text.size();
                    double x;
                    if (comma == std::string::npos ||
                        !param_detail::parseNumber(text.substr(pos, comma - pos), x) ||
                        (i == 2 && text.find(',', pos) != std::string::npos))
                        param_detail::refuse(what, "3 numbers, each in " + range.text(),
                                             "'" + text + "'");
                    param_detail::checkRange(x, range, what, "3 numbers, each in ");
                    v[i] = x;
                    pos = comma + 1;
                }
                t.*m = v;
            };
            e.check = [m, range](const T &t, const std::string &what)
            {
                for (int i = 0; i < 3; ++i)
                    param_detail::checkRange((t.*m)[i], range, what, "3 numbers, each in ");
            };
            entries_.push_back(std::move(e));
            return *this;
        }

        /// A field of enum (or any copyable) type E named by the given words.
        template <typename E>
        ParamTable &choice(const std::string &key, E T::*m,
                           std::vector<std::pair<std::string, E>> names, const std::string &field,
                           const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Choice, ParamRange());
            for (const auto &n : names)
                e.choices.push_back(n.first);
            const std::string allowed = e.allowed();
            e.get = [m, names](const T &t)
            {
                for (const auto &n : names)
                    if (n.second == t.*m)
                        return n.first;
                return std::string("?");
            };
            e.set = [m, names, allowed](T &t, const std::string &text, const std::string &what)
            {
                for (const auto &n : names)
                    if (n.first == text)
                    {
                        t.*m = n.second;
                        return;
                    }
                param_detail::refuse(what, allowed, "'" + text + "'");
            };
            e.check = [](const T &, const std::string &) {};
            entries_.push_back(std::move(e));
            return *this;
        }

        ParamTable &text(const std::string &key, std::string T::*m, const std::string &field,
                         const std::string &doc)
        {
            Entry e = base(key, field, doc, ParamKind::Text, ParamRange());
            e.get = [m](const T &t) { return t.*m; };
            e.set = [m](T &t, const std::string &text, const std::string &) { t.*m = text; };
            e.check = [](const T &, const std::string &) {};
            entries_.push_back(std::move(e));
            return *this;
        }

        /// Adds an entry built by hand (key, field, doc, kind, get, set and check filled in).
        ParamTable &custom(Entry e)
        {
            entries_.push_back(std::move(e));
            return *this;
        }

        /// Adds the entries of a member's table (keys prefixed, some left out), bound through m.
        template <typename U>
        ParamTable &include(const ParamTable<U> &sub, U T::*m, const std::string &prefix = "",
                            const std::set<std::string> &leaveOut = {})
        {
            for (const auto &s : sub.entries())
            {
                if (leaveOut.count(s.key) != 0)
                    continue;
                Entry e = base(prefix + s.key, s.field, s.doc, s.kind, s.range);
                e.choices = s.choices;
                e.get = [m, g = s.get](const T &t) { return g(t.*m); };
                e.set = [m, f = s.set](T &t, const std::string &text, const std::string &what)
                { f(t.*m, text, what); };
                e.check = [m, c = s.check](const T &t, const std::string &what) { c(t.*m, what); };
                entries_.push_back(std::move(e));
            }
            return *this;
        }

        /// Adds the entries of a base class's table (T derives from U).
        template <typename U>
        ParamTable &inherit(const ParamTable<U> &sub)
        {
            static_assert(std::is_base_of_v<U, T>, "inherit() takes a base class's table");
            for (const auto &s : sub.entries())
            {
                Entry e = base(s.key, s.field, s.doc, s.kind, s.range);
                e.choices = s.choices;
                e.get = [g = s.get](const T &t) { return g(t); };
                e.set = [f = s.set](T &t, const std::string &text, const std::string &what)
                { f(t, text, what); };
                e.check = [c = s.check](const T &t, const std::string &what) { c(t, what); };
                entries_.push_back(std::move(e));
            }
            return *this;
        }

        /// A copy without the entries called keys.
        ParamTable without(const std::set<std::string> &keys) const
        {
            ParamTable t;
            for (const auto &e : entries_)
                if (keys.count(e.key) == 0)
                    t.entries_.push_back(e);
            return t;
        }

        const std::vector<Entry> &entries() const { return entries_; }

        /// The entry called key, or nullptr.
        const Entry *find(const std::string &key) const
        {
            for (const auto &e : entries_)
                if (e.key == key)
                    return &e;
            return nullptr;
        }

        /// Throws InvalidInput naming the first field (ParamEntry::field) out of its range.
        void check(const T &t) const
        {
            for (const auto &e : entries_)
                e.check(t, e.field);
        }

    private:
        static Entry base(const std::string &key, const std::string &field, const std::string &doc,
                          ParamKind kind, ParamRange range)
        {
            Entry e;
            e.key = key;
            e.field = field;
            e.doc = doc;
            e.kind = kind;
            e.range = range;
            return e;
        }

        std::vector<Entry> entries_;
    };
}  // namespace hire

#endif
