#include "core/common/error.h"

namespace dexplan {

std::string Error::toString() const
{
    std::string s;
    for (const std::string* part : {&file, &place}) {
        if (!part->empty()) {
            s += *part;
            s += ": ";
        }
    }
    return s + message;
}

Error Error::within(const std::string& outerPlace) const
{
    Error e = *this;
    if (outerPlace.empty())
        return e;
    if (e.place.empty())
        e.place = outerPlace;
    else if (e.place.front() == '[')
        e.place = outerPlace + e.place;
    else
        e.place = outerPlace + "." + e.place;
    return e;
}

} // namespace dexplan
