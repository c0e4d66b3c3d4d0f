// A new OS/360 volume on a 2314 pack image, as the operator's utility writes one (m44 pack
// init): IPL records, VOL1 and an empty VTOC, written offline before the pack is mounted.
#pragma once

#include "devices/disk_2314/ckd_image.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/volume.h"

#include <filesystem>
#include <string>

namespace emu::test {

inline void init_volume(const std::filesystem::path& pack, const std::string& volser = "ANIM01") {
    dev::CkdImage image = dev::CkdImage::create(pack);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume::init(store, volser, "M44");
    image.sync();
}

} // namespace emu::test
