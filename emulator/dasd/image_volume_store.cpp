// VolumeStore over a CkdImage; see image_volume_store.h.
#include "emulator/dasd/image_volume_store.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <string>

namespace emu::dasd {

namespace {

std::string place(const dev::CkdImage& image, std::uint16_t cylinder, std::uint16_t head,
                  std::uint8_t record) {
    return image.path().string() + ": cyl " + std::to_string(cylinder) + " head " +
           std::to_string(head) + " rec " + std::to_string(record);
}

} // namespace

dev::CkdTrack ImageVolumeStore::read_track(std::uint16_t cylinder, std::uint16_t head) {
    return m_image.read_track(cylinder, head);
}

std::optional<FoundRecord> ImageVolumeStore::search_key(TrackNumber first, TrackNumber last,
                                                        std::span<const std::uint8_t> key) {
    for (TrackNumber track = first; track <= last; ++track) {
        const dev::CkdTrack read =
            m_image.read_track(static_cast<std::uint16_t>(track / dev::CkdImage::heads),
                               static_cast<std::uint16_t>(track % dev::CkdImage::heads));
        for (std::size_t i = 1; i < read.records.size(); ++i) {
            const dev::CkdRecord& record = read.records[i];
            if (record.key.size() == key.size() &&
                std::equal(record.key.begin(), record.key.end(), key.begin())) {
                return FoundRecord{record.count, record.key, record.data};
            }
        }
    }
    return std::nullopt;
}

void ImageVolumeStore::write_key_data(std::uint16_t cylinder, std::uint16_t head,
                                      std::uint8_t record, std::span<const std::uint8_t> key,
                                      std::span<const std::uint8_t> data) {
    dev::CkdTrack track = m_image.read_track(cylinder, head);
    const auto found =
        std::find_if(track.records.begin(), track.records.end(), [&](const dev::CkdRecord& r) {
            return r.count.record == record && r.count.cylinder == cylinder && r.count.head == head;
        });
    if (found == track.records.end()) {
        throw emu::InputError(place(m_image, cylinder, head, record) + ": no such record");
    }
    if (found->key.size() != key.size() || found->data.size() != data.size()) {
        throw emu::InputError(place(m_image, cylinder, head, record) + ": record has KL " +
                              std::to_string(found->key.size()) + " DL " +
                              std::to_string(found->data.size()) + ", not KL " +
                              std::to_string(key.size()) + " DL " + std::to_string(data.size()));
    }
    found->key.assign(key.begin(), key.end());
    found->data.assign(data.begin(), data.end());
    write(track);
}

void ImageVolumeStore::write_records(std::uint16_t cylinder, std::uint16_t head,
                                     std::uint8_t from_record,
                                     std::span<const dev::CkdRecord> records) {
    dev::CkdTrack track = m_image.read_track(cylinder, head);
    if (from_record > track.records.size() ||
        (from_record > 0 && track.records[from_record - 1].count.record != from_record - 1)) {
        throw emu::InputError(place(m_image, cylinder, head, from_record) + ": record " +
                              std::to_string(from_record - 1) +
                              " to write after is not on the track");
    }
    track.records.resize(from_record);
    std::uint8_t expected = from_record;
    for (const dev::CkdRecord& record : records) {
        if (record.count.cylinder != cylinder || record.count.head != head ||
            record.count.record != expected || record.key.size() != record.count.key_length ||
            record.data.size() != record.count.data_length) {
            throw emu::InputError(place(m_image, cylinder, head, expected) +
                                  ": count to write does not match its place or its lengths");
        }
        track.records.push_back(record);
        ++expected;
    }
    write(track);
}

void ImageVolumeStore::write(const dev::CkdTrack& track) {
    m_image.write_track(track);
    ++m_track_writes;
    if (m_after_write) {
        m_after_write(m_track_writes);
    }
}

} // namespace emu::dasd
