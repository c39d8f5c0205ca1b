#include "hire/episode/PlannerVariant.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "hire/core/Types.h"
#include "hire/planners/PlannerFactory.h"

namespace hire::episode
{
    namespace
    {
        std::string trim(const std::string &s)
        {
            const auto a = s.find_first_not_of(" \t");
            const auto b = s.find_last_not_of(" \t");
            return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
        }

        void requireKnownBase(const std::string &base, const std::string &spec)
        {
            const std::vector<std::string> known = planners::explorationPlannerNames();
            if (std::find(known.begin(), known.end(), base) != known.end())
                return;
            std::string list;
            for (const std::string &k : known)
                list += (list.empty() ? "" : ", ") + k;
            throw InvalidInput("unknown planner '" + base + "' in '" + spec + "' (known: " + list +
                               "; a variant is written planner[name=value,...])");
        }
    }  // namespace

    PlannerVariant PlannerVariant::parse(const std::string &spec)
    {
        PlannerVariant v;
        const auto open = spec.find('[');
        v.base = trim(spec.substr(0, open));
        requireKnownBase(v.base, spec);
        if (open == std::string::npos)
            return v;
        if (spec.back() != ']' || spec.find('[', open + 1) != std::string::npos ||
            spec.find(']') != spec.size() - 1)
            throw InvalidInput("planner variant '" + spec +
                               "' must be written planner[name=value,...]");
        const std::string body = spec.substr(open + 1, spec.size() - open - 2);
        std::set<std::string> names;
        std::size_t from = 0;
        while (from <= body.size())
        {
            const auto comma = std::min(body.find(',', from), body.size());
            const std::string item = trim(body.substr(from, comma - from));
            const auto eq = item.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
                throw InvalidInput("planner variant '" + spec + "': '" + item +
                                   "' must be name=value");
            const std::string name = trim(item.substr(0, eq));
            if (!names.insert(name).second)
                throw InvalidInput("planner variant '" + spec + "' sets " + name + " twice");
            v.params.emplace_back(name, trim(item.substr(eq + 1)));
            from = comma + 1;
        }
        return v;
    }

    std::string PlannerVariant::label() const
    {
        if (params.empty())
            return base;
        std::string s = base + "[";
        for (std::size_t i = 0; i < params.size(); ++i)
            s += (i > 0 ? "," : "") + params[i].first + "=" + params[i].second;
        return s + "]";
    }

    std::string PlannerVariant::tag() const
    {
        std::string s = base;
        for (const auto &[name, value] : params)
            s += "." + name + "-" + value;
        for (char &c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
                c = '_';
        return s;
    }

    std::vector<std::string> splitPlannerList(const std::string &text)
    {
        std::vector<std::string> out;
        std::string item;
        int depth = 0;
        for (char c : text)
        {
            depth += c == '[' ? 1 : c == ']' ? -1 : 0;
            if (c == ',' && depth <= 0)
            {
                if (!trim(item).empty())
                    out.push_back(trim(item));
                item.clear();
                continue;
            }
            item += c;
        }
        if (!trim(item).empty())
            out.push_back(trim(item));
        return out;
    }
}  // namespace hire::episode
