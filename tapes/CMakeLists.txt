# The tapes and card decks the installation ships with.
# Sources live in tapes/decks (card decks: one line a card, at most 80 columns). The build
# (1) embeds the default decks in m44, and (2) punches every deck into a card-image file of
# 80-byte EBCDIC records under build/.../tapes/, checking each card on the way.

# The decks m44 carries: demo (the list job's) and manwoman (the main job's).
set(embedded_cpp "")
foreach(deck demo manwoman)
  set(in ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck}.deck)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${deck}_deck.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${in} -DOUTPUT=${out}
            -DFUNCTION=embedded_${deck}_deck -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${in} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding tapes/decks/${deck}.deck")
  list(APPEND embedded_cpp ${out})
endforeach()

m44_library(m44_tapes SOURCES ${embedded_cpp})

# Card images: 80-byte EBCDIC records, as the 2540 would read them.
set(deck_sources demo manwoman)
set(card_images "")
foreach(deck IN LISTS deck_sources)
  set(in ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck}.deck)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${deck}.cards)
  add_custom_command(
    OUTPUT ${out}
    COMMAND m44 deck punch ${in} ${out}
    DEPENDS m44 ${in}
    COMMENT "Punching tapes/decks/${deck}.deck into card images")
  list(APPEND card_images ${out})
endforeach()
add_custom_target(card_images ALL DEPENDS ${card_images})
