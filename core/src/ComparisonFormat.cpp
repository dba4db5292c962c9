#include "ComparisonFormat.h"

#include <cmath>
#include <iomanip>

namespace pathlab::core
{

std::string formatNumber(double x)
{
    if (!std::isfinite(x))
        return {};
    std::ostringstream out;
    out << std::setprecision(10) << x;
    return out.str();
}

std::string shortNumber(double x)
{
    if (!std::isfinite(x))
        return "n/a";
    std::ostringstream out;
    out << std::setprecision(4) << x;
    return out.str();
}

std::string listed(const std::ostringstream &detail)
{
    std::string text = detail.str();
    if (text.size() >= 2 && text.compare(text.size() - 2, 2, "; ") == 0)
        text.resize(text.size() - 2);
    return text;
}

std::string quartileCell(const Quartiles &q, int precision)
{
    if (q.count == 0)
        return "–";
    std::ostringstream out;
    out << std::fixed << std::setprecision(precision) << q.median << " [" << q.q1 << ", " << q.q3 << "]";
    return out.str();
}

std::vector<double> metricValues(const std::vector<const RunRecord *> &runs, const std::string &name, bool solvedOnly)
{
    std::vector<double> out;
    for (const RunRecord *r : runs)
        if (!solvedOnly || r->solved())
            out.push_back(r->number(name));
    return out;
}

RunsByCell groupRuns(const std::vector<RunRecord> &records)
{
    RunsByCell byCell;
    for (const RunRecord &r : records)
        byCell[{r.scene, r.label}].push_back(&r);
    return byCell;
}

}  // namespace pathlab::core
