// Host locks on image files; see image_lock.h.
#include "devices/common/image_lock.h"

#include "emulator/core/error.h"

#include <cerrno>
#include <cstring>
#include <sys/file.h>

namespace dev {

void lock_image(int fd, ImageLock lock, const std::string& what) {
    const int operation = (lock == ImageLock::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
    int result = 0;
    do {
        result = ::flock(fd, operation);
    } while (result != 0 && errno == EINTR);
    if (result == 0) {
        return;
    }
    if (errno == EWOULDBLOCK) {
        throw emu::InputError(
            what + (lock == ImageLock::exclusive
                        ? ": in use: it is open elsewhere (another m44, or another drive); a "
                          "second writer is refused, since the two would lose each other's "
                          "writes: wait for the other to finish, or work on a copy"
                        : ": being written elsewhere (another m44, or another drive); a reader is "
                          "refused until the writer finishes, since it could see a volume half "
                          "written"));
    }
    throw emu::InputError(what + ": cannot lock it: " + std::strerror(errno));
}

} // namespace dev
