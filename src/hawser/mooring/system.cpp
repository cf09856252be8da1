#include "hawser/mooring/system.hpp"

#include <algorithm>

namespace hawser::mooring {

namespace {
template <class T> const T* find_numbered(const std::vector<T>& items, int n) {
    const auto it =
        std::find_if(items.begin(), items.end(), [n](const T& item) { return item.number == n; });
    return it == items.end() ? nullptr : &*it;
}
} // namespace

const line::LineCharacteristic* MooringSystem::find_characteristic(int n) const {
    return find_numbered(characteristics, n);
}
const line::Buoy* MooringSystem::find_buoy(int n) const {
    return find_numbered(buoys, n);
}
const LineData* MooringSystem::find_line(int n) const {
    return find_numbered(lines, n);
}

} // namespace hawser::mooring
