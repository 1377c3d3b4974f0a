#pragma once
// The sweep's fingerprint of the texts that decide its rows: common/fingerprint.h.
#include "common/fingerprint.h"

namespace hic::sweep {

using hic::Fingerprint;

}  // namespace hic::sweep
