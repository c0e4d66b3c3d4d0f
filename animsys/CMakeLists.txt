# The animation system (the thesis's chapters 3 and 4): its data layer first, arrays in the
# array area of emulated core (docs/layouts.md sections 2-10 and 13), its libraries and indexes on
# the 2314 packs through the dataset services (sections 11 and 12), and the batch input of
# R-I6 (docs/batch-input.md); the activity interpreter of the scenes (docs/scenes.md).
m44_library(m44_animsys SOURCES
  core/routines.cpp
  core/core_charges.cpp
  core/array_area.cpp
  core/work_array.cpp
  core/upic_array.cpp
  core/spic_array.cpp
  core/spic_rows.cpp
  core/row_table.cpp
  core/angle_table.cpp
  core/sequence_table.cpp
  core/activity_table.cpp
  core/control_curve.cpp
  core/film_table.cpp
  core/frame_set.cpp
  picture/short_math.cpp
  picture/geometry_cost.cpp
  picture/upic_ops.cpp
  picture/spic_ops.cpp
  picture/spic_graft.cpp
  picture/pose.cpp
  picture/inbetween.cpp
  library/index_rows.cpp
  library/libraries.cpp
  library/library_references.cpp
  library/library_tape.cpp
  library/work_dataset.cpp
  sequence/motion_mapping.cpp
  sequence/sequence_frames.cpp
  sequence/sequence_frames_structural.cpp
  sequence/sequence_kinds_primary.cpp
  sequence/sequence_kinds_secondary.cpp
  sequence/sequence_kinds_structural.cpp
  sequence/measure.cpp
  sequence/convert.cpp
  scene/scene_cost.cpp
  scene/control_paths.cpp
  scene/envelope.cpp
  scene/placement.cpp
  scene/scene_frames.cpp
  scene/camera.cpp
  scene/mask.cpp
  batch/deck.cpp
  batch/deck_cards.cpp
  batch/deck_items.cpp
  batch/deck_sequences.cpp
  batch/deck_sequences_primary.cpp
  batch/deck_sequences_secondary.cpp
  batch/deck_loader.cpp
  batch/deck_loader_build.cpp
  batch/deck_loader_charges.cpp
  batch/deck_loader_job.cpp
  jobs/printer_listing.cpp
  jobs/motion_job.cpp
  display/picture_display.cpp
  display/film_output.cpp
  display/buffer_loads.cpp
  DEPENDS m44_services m44_tape_labels m44_hfp m44_text m44_datasets m44_graphics m44_plotting)
