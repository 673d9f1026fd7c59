// How many fields an aggregate has, at compile time: the most initializers T{...} accepts, each one an
// AnyField that converts to whatever the field's type is. For the C API's mirrors (capi/charcoal_c.cpp):
// a field added to a C++ structure and not to its C mirror, or the other way round, stops the build, where
// equal sizes alone miss a field that fits in padding. Structures with array members cannot be counted so
// (an array takes one initializer per element); their sizes are compared instead.
#pragma once

#include <cstddef>

namespace charcoal::capi {

struct AnyField {
    template <class T> operator T() const; // declared only: used in unevaluated requires-expressions
};

template <class T, class... Fields> constexpr size_t fieldCount() {
    if constexpr (requires { T{Fields{}..., AnyField{}}; })
        return fieldCount<T, Fields..., AnyField>();
    else
        return sizeof...(Fields);
}

} // namespace charcoal::capi
