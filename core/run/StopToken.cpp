#include "run/StopToken.h"

namespace sa {

namespace {
constinit const StopToken kNone;
}  // namespace

const StopToken& StopToken::none() noexcept {
    return kNone;
}

}  // namespace sa
