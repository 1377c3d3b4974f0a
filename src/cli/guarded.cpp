#include "cli/guarded.h"

#include <iostream>
#include <new>

#include "cli/exit_codes.h"
#include "common/error.h"

namespace hic::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "hic-sim: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const IoError& e) {
    std::cerr << "hic-sim: I/O error: " << e.what() << '\n';
    return kExitIoError;
  } catch (const std::bad_alloc&) {
    std::cerr << "hic-sim: out of memory\n";
    return kExitIoError;
  } catch (const std::exception& e) {
    std::cerr << "hic-sim: internal error (a bug in hic-sim; please report it with the command "
                 "and its input files): "
              << e.what() << '\n';
    return kExitInternal;
  }
}

}  // namespace hic::cli
