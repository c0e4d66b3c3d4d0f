// VolumeStore over a Hercules CKD pack image held by dev::CkdImage, for the operator's offline
// utilities (`m44 pack`, like Hercules' dasdinit/dasdload working on the image file). Each
// write is one CkdImage::write_track of the whole slot (one pwrite): a process killed at any
// moment leaves each track either as it was or as written (docs/volumes-2314.md).
#pragma once

#include "emulator/dasd/volume_store.h"

#include <cstdint>
#include <functional>

namespace emu::dasd {

class ImageVolumeStore final : public VolumeStore {
public:
    explicit ImageVolumeStore(dev::CkdImage& image) : m_image(image) {}

    std::uint16_t cylinders() const override { return m_image.cylinders(); }
    dev::CkdTrack read_track(std::uint16_t cylinder, std::uint16_t head) override;
    std::optional<FoundRecord> search_key(TrackNumber first, TrackNumber last,
                                          std::span<const std::uint8_t> key) override;
    void write_key_data(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record,
                        std::span<const std::uint8_t> key,
                        std::span<const std::uint8_t> data) override;
    void write_records(std::uint16_t cylinder, std::uint16_t head, std::uint8_t from_record,
                       std::span<const dev::CkdRecord> records) override;
    void sync() override { m_image.sync(); }

    // Track writes so far, and a hook called after each one (tests use it to kill the process
    // after the Nth write).
    std::uint64_t track_writes() const { return m_track_writes; }
    void set_after_write(std::function<void(std::uint64_t)> hook) {
        m_after_write = std::move(hook);
    }

private:
    void write(const dev::CkdTrack& track);

    dev::CkdImage& m_image;
    std::uint64_t m_track_writes = 0;
    std::function<void(std::uint64_t)> m_after_write;
};

} // namespace emu::dasd
