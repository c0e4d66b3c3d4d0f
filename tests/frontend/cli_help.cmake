# The help of the m44 command line, checked against itself and against README.md.
#   -DM44=... -DMODE=readme -DREADME=README.md: README's usage block (the fenced block that
#     starts with "m44 run ") is `m44 --help` after its title line and the blank line, exactly.
#   -DMODE=help: every subcommand and verb `m44 --help` lists answers --help (the subcommands
#     -h too) with its own usage on stdout ("usage: m44 SUB ..."), nothing on stderr, exit 0.
#   -DMODE=usage: every one of them refuses an unknown option with a message naming it and the
#     subcommand's usage on stderr, nothing on stdout, exit 2; an unknown verb likewise.
cmake_minimum_required(VERSION 3.25) # quoted words are words (CMP0054), not variables
execute_process(COMMAND "${M44}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE help
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "m44 --help: exit ${rc}, stderr '${err}'")
endif()

if(MODE STREQUAL "readme")
  file(READ "${README}" readme)
  string(FIND "${readme}" "\n```\nm44 run " start)
  if(start EQUAL -1)
    message(FATAL_ERROR "README.md has no fenced block that starts with 'm44 run '")
  endif()
  math(EXPR start "${start} + 5")
  string(SUBSTRING "${readme}" ${start} -1 rest)
  string(FIND "${rest}" "\n```" end)
  math(EXPR end "${end} + 1")
  string(SUBSTRING "${rest}" 0 ${end} block)
  string(FIND "${help}" "\n\nm44 run " body)
  if(body EQUAL -1)
    message(FATAL_ERROR "m44 --help does not list m44 run after its title:\n${help}")
  endif()
  string(SUBSTRING "${help}" 0 ${body} title)
  if(title MATCHES "\n")
    message(FATAL_ERROR "m44 --help has more than a title line before m44 run:\n${title}")
  endif()
  math(EXPR body "${body} + 2")
  string(SUBSTRING "${help}" ${body} -1 listing)
  if(NOT block STREQUAL listing)
    file(WRITE "${WORK}/readme_block.txt" "${block}")
    file(WRITE "${WORK}/help_listing.txt" "${listing}")
    message(FATAL_ERROR "README.md's usage block and m44 --help differ: diff "
                        "${WORK}/readme_block.txt ${WORK}/help_listing.txt")
  endif()
  message(STATUS "README.md's usage block is m44 --help")
  return()
endif()

# The subcommands and verbs as the help lists them: the lower-case words that open each
# "m44 ..." line ("m44 pack ls PACK" -> pack and "pack ls").
string(REPLACE "\n" ";" lines "${help}")
set(subcommands "")
set(verbs "")
foreach(line IN LISTS lines)
  if(line MATCHES "^m44 ([a-z]+)( [a-z]+)?( |$)")
    list(APPEND subcommands "${CMAKE_MATCH_1}")
    if(CMAKE_MATCH_2)
      list(APPEND verbs "${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
    endif()
  endif()
endforeach()
list(REMOVE_DUPLICATES subcommands)
set(want_subcommands run play scene list config study lib pack tape plot display deck)
if(NOT subcommands STREQUAL want_subcommands)
  message(FATAL_ERROR "m44 --help lists '${subcommands}', not '${want_subcommands}'")
endif()
list(LENGTH verbs verb_count)
if(NOT verb_count EQUAL 16)
  message(FATAL_ERROR "m44 --help lists ${verb_count} verbs, not 16: ${verbs}")
endif()

# The leaves: subcommands without verbs, and every verb.
set(leaves "${verbs}")
foreach(subcommand IN LISTS subcommands)
  if(NOT "${verbs}" MATCHES "(^|;)${subcommand} ")
    list(APPEND leaves "${subcommand}")
  endif()
endforeach()

function(m44_answer words expect_rc expect_out expect_err)
  string(REPLACE " " ";" args "${words}")
  execute_process(COMMAND "${M44}" ${args} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(JOIN " " line "m44" ${args} ${ARGN})
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "${line}: exit ${rc}, not ${expect_rc}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  string(LENGTH "${expect_out}" n)
  string(SUBSTRING "${out}" 0 ${n} start)
  if(NOT start STREQUAL expect_out OR (expect_out STREQUAL "" AND NOT out STREQUAL ""))
    message(FATAL_ERROR "${line}: stdout does not start with '${expect_out}':\n${out}")
  endif()
  string(LENGTH "${expect_err}" n)
  string(SUBSTRING "${err}" 0 ${n} start)
  if(NOT start STREQUAL expect_err OR (expect_err STREQUAL "" AND NOT err STREQUAL ""))
    message(FATAL_ERROR "${line}: stderr does not start with '${expect_err}':\n${err}")
  endif()
  message(STATUS "${line}: exit ${rc}")
endfunction()

if(MODE STREQUAL "help")
  # -h is the same path as --help (dispatch.cpp): asked of the subcommands alone, since each
  # run of m44 costs about a second of CI time.
  foreach(words IN LISTS subcommands verbs)
    m44_answer("${words}" 0 "usage: m44 ${words} " "" --help)
  endforeach()
  foreach(words IN LISTS subcommands)
    m44_answer("${words}" 0 "usage: m44 ${words} " "" -h)
  endforeach()
elseif(MODE STREQUAL "usage")
  foreach(words IN LISTS leaves)
    string(REGEX REPLACE " .*" "" subcommand "${words}")
    m44_answer("${words}" 2 ""
               "m44 ${words}: unknown option --no-such-option\nusage: m44 ${subcommand} "
               --no-such-option)
  endforeach()
  foreach(words IN LISTS subcommands)
    if("${verbs}" MATCHES "(^|;)${words} ")
      m44_answer("${words}" 2 ""
                 "m44 ${words}: unknown subcommand 'frobnicate': give " frobnicate)
    endif()
  endforeach()
else()
  message(FATAL_ERROR "MODE is readme, help or usage, not '${MODE}'")
endif()
