// Locking a host image file (a 2314 pack, an AWS tape) while a device has it open, so that two
// processes never write one image at once: a writer holds an exclusive lock, a reader a shared
// one, both taken without waiting (flock(2), LOCK_NB) for the life of the open file. A second
// writer, or a reader while a writer works, is refused with a message naming the file; two
// readers share. The lock belongs to the open file, so it goes with the descriptor (and with the
// process, however it ends: a killed writer leaves no lock behind).
//
// Not a device fact: the 360 had one CPU on a pack's control unit at a time (or RESERVE on a
// shared 2314); this is the host's rule for its files, named in docs/faithfulness.md.
#pragma once

#include <string>

namespace dev {

enum class ImageLock : unsigned char { shared, exclusive };

// Locks the open file `fd`; throws emu::InputError naming `what` (e.g. "2314 pack 'x.2314'")
// when another open holds a lock that conflicts. The caller closes fd on a throw.
void lock_image(int fd, ImageLock lock, const std::string& what);

} // namespace dev
