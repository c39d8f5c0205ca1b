#ifndef HIRE_PLANNERS_PLANNER_PARAMS_H
#define HIRE_PLANNERS_PLANNER_PARAMS_H

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "hire/core/ParamTable.h"

namespace hire::planners
{
    /**
     * An OMPL planner parameter that knows what it holds: its kind, its allowed values and its
     * meaning (a ParamTable row). Configuration readers and the generated documentation read
     * these instead of guessing a type from the value's text.
     */
    class DescribedParam : public ompl::base::GenericParam
    {
    public:
        using ompl::base::GenericParam::GenericParam;
        virtual ParamKind kind() const = 0;
        /// The accepted values as text ("[0, 1]", "an integer in [1, 100]", "true or false").
        virtual std::string allowed() const = 0;
        /// One-line meaning, with the unit.
        virtual std::string doc() const = 0;
    };

    /// OMPL's range suggestion for a row: "lo:step:hi" (integers step 1), "0,1" for flags.
    template <typename T>
    std::string omplRangeSuggestion(const ParamEntry<T> &e)
    {
        if (e.kind == ParamKind::Bool)
            return "0,1";
        if (e.kind == ParamKind::Choice)
        {
            std::string s;
            for (const auto &c : e.choices)
                s += (s.empty() ? "" : ",") + c;
            return s;
        }
        double step = 1.0;
        if (e.kind != ParamKind::Integer && e.range.hi > e.range.lo)
            step = std::pow(10.0, std::floor(std::log10((e.range.hi - e.range.lo) / 100.0)));
        return formatNumber(e.range.lo) + ":" + formatNumber(step) + ":" + formatNumber(e.range.hi);
    }

    /// A ParamTable row of a parameters struct T bound to one instance of it, as an OMPL
    /// parameter. A value is parsed into a copy, the copy validated whole (cross-field rules
    /// included), and only then assigned: a refused value leaves the planner unchanged and
    /// setValue() returns false (OMPL's ParamSet::setParam() then returns false too).
    template <typename T>
    class TableParam : public DescribedParam
    {
    public:
        using Validate = std::function<void(const T &)>;

        TableParam(const ParamEntry<T> &entry, T *params, Validate validate)
            : DescribedParam(entry.key),
              entry_(entry),
              params_(params),
              validate_(std::move(validate))
        {
            setRangeSuggestion(omplRangeSuggestion(entry));
        }

        bool setValue(const std::string &value) override
        {
            // OMPL writes flags as 0 and 1.
            std::string text = value;
            if (entry_.kind == ParamKind::Bool && (text == "0" || text == "1"))
                text = text == "1" ? "true" : "false";
            T copy = *params_;
            try
            {
                entry_.set(copy, text, "planner parameter " + entry_.key);
                validate_(copy);
            }
            catch (const InvalidInput &e)
            {
                OMPL_WARN("%s", e.what());
                return false;
            }
            *params_ = copy;
            return true;
        }

        std::string getValue() const override
        {
            const std::string v = entry_.get(*params_);
            if (entry_.kind == ParamKind::Bool)
                return v == "true" ? "1" : "0";
            return v;
        }

        ParamKind kind() const override { return entry_.kind; }
        std::string allowed() const override { return entry_.allowed(); }
        std::string doc() const override { return entry_.doc; }

    private:
        ParamEntry<T> entry_;
        T *params_;
        Validate validate_;
    };

    /// Declares every row of table in ps as a TableParam bound to *params (which must outlive
    /// ps), validated by validate (by default T::validate()).
    template <typename T>
    void declareParams(
        ompl::base::ParamSet &ps, const ParamTable<T> &table, T *params,
        typename TableParam<T>::Validate validate = [](const T &p) { p.validate(); })
    {
        for (const auto &e : table.entries())
            ps.add(std::make_shared<TableParam<T>>(e, params, validate));
    }
}  // namespace hire::planners

#endif
