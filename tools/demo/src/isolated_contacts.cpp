#include "contour/demo/isolated_contacts.hpp"

#include <algorithm>

namespace contour::demo {
namespace {

bool meets_another(const std::vector<Polyline3>& contacts, size_t which, double reach)
{
    const double reach2 = reach * reach;
    for (size_t other = 0; other < contacts.size(); ++other) {
        if (other == which) continue;
        for (const Vec3& p : contacts[which].points)
            for (const Vec3& q : contacts[other].points)
                if ((p - q).squaredNorm() <= reach2) return true;
    }
    return false;
}

}  // namespace

int32_t remove_isolated_short_contacts(std::vector<Polyline3>& contacts, const IsolationOptions& options)
{
    std::vector<bool> isolated(contacts.size(), false);
    for (size_t k = 0; k < contacts.size(); ++k)
        isolated[k] = contacts[k].length() < options.max_length_m && !meets_another(contacts, k, options.reach_m);
    std::vector<Polyline3> kept;
    for (size_t k = 0; k < contacts.size(); ++k)
        if (!isolated[k]) kept.push_back(std::move(contacts[k]));
    const auto removed = static_cast<int32_t>(contacts.size() - kept.size());
    contacts = std::move(kept);
    return removed;
}

}  // namespace contour::demo
