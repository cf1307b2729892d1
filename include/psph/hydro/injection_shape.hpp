#pragma once
// InjectionShape: how an injected energy is shared among the particles that receive it
// (energy_injection.hpp), with its parameter-file names.
#include "psph/core/named_choice.hpp"

namespace psph {

enum class InjectionShape { tophat, kernel };  // equal shares, or by the kernel weight
inline constexpr ChoiceTable<InjectionShape, 2> injection_shape_choices{{
    {"tophat", InjectionShape::tophat},
    {"kernel", InjectionShape::kernel},
}};

}  // namespace psph
