# Every repository path a page names must exist: a README that points at a renamed script, scene,
# header or docs page misleads the newcomer it is written for.
#   cmake -DSOURCE_DIR=<repo> -DDOCUMENTS=README.md,docs/README.md -P check_readme_paths.cmake
# DOCUMENTS are comma-separated, relative to SOURCE_DIR or absolute. Fails naming page, line and
# path. What counts as a path a page names:
# - in `code` spans and fenced code blocks (but not their shell comments), every word with a
#   slash in it, a leading ./ dropped (scripts/plot_run.py, data/thesis-logs/, ./scripts/setup.sh);
#   lf/... names a header folder, looked up under controller/, sim/ and hw/include;
# - the target of every Markdown link [text](target), relative to the page, #anchor dropped.
# Left out, as things a run writes or that live outside the repository: build/... and
# build-*/... (build outputs), runs/... (run folders), a word right after -o or --out (a file
# the command writes), and words that start with anything but a letter, digit, _ or . or hold
# more than letters, digits and -_./* (~/..., $HOME/..., /usr/..., https://..., #!/usr/...).
if(NOT SOURCE_DIR OR NOT DOCUMENTS)
  message(FATAL_ERROR "check_readme_paths: pass -DSOURCE_DIR=<repository> -DDOCUMENTS=a.md,b.md")
endif()
string(REPLACE "," ";" documents "${DOCUMENTS}")
set(missing "")
set(checked 0)

# Records `path` (as the page wrote it) as missing unless `resolved` exists.
macro(expect_exists page n path resolved)
  math(EXPR checked "${checked} + 1")
  if(NOT EXISTS "${resolved}")
    list(APPEND missing "${page}:${n}: ${path}")
  endif()
endmacro()

foreach(doc IN LISTS documents)
  if(IS_ABSOLUTE "${doc}")
    set(page "${doc}")
  else()
    set(page "${SOURCE_DIR}/${doc}")
  endif()
  if(NOT EXISTS "${page}")
    list(APPEND missing "${doc}: the page itself")
    continue()
  endif()
  get_filename_component(page_dir "${page}" DIRECTORY)
  file(READ "${page}" text)
  # One list element per line: take out what CMake lists would treat specially first.
  string(REPLACE ";" " " text "${text}")
  string(REPLACE "\\" " " text "${text}")
  string(REPLACE "[" "<" text "${text}")
  string(REPLACE "]" ">" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(n 0)
  set(in_fence FALSE)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "^[ \t]*```")
      if(in_fence)
        set(in_fence FALSE)
      else()
        set(in_fence TRUE)
      endif()
      continue()
    endif()
    # Markdown links, now <text>(target).
    string(REGEX MATCHALL ">\\([^)# ]+" links "${line}")
    foreach(link IN LISTS links)
      string(SUBSTRING "${link}" 2 -1 target)
      if(NOT target MATCHES "://")
        expect_exists("${doc}" ${n} "${target}" "${page_dir}/${target}")
      endif()
    endforeach()
    if(in_fence)
      string(REGEX REPLACE "(^|[ \t])#.*$" "" code "${line}")  # a shell comment is prose
    else()
      string(REGEX MATCHALL "`[^`]+`" spans "${line}")
      string(JOIN " " code ${spans})
    endif()
    string(REGEX MATCHALL "[^ \t`\"'(),|=<>]+" words "${code}")
    set(previous "")
    foreach(word IN LISTS words)
      set(path "${word}")
      string(REGEX REPLACE "^\\./" "" path "${path}")
      string(REGEX REPLACE "[.:]+$" "" path "${path}")
      if(NOT path MATCHES "/" OR NOT path MATCHES "^[A-Za-z0-9_.][-A-Za-z0-9_./*]*$"
         OR previous MATCHES "^(-o|--out)$" OR path MATCHES "^(build|build-[^/]*|runs)/")
        # not a path of the repository
      elseif(path MATCHES "^lf/")
        set(found "")
        foreach(root controller/include sim/include hw/include)
          if(EXISTS "${SOURCE_DIR}/${root}/${path}")
            set(found "${SOURCE_DIR}/${root}/${path}")
          endif()
        endforeach()
        expect_exists("${doc}" ${n} "${path}" "${found}")
      else()
        expect_exists("${doc}" ${n} "${path}" "${SOURCE_DIR}/${path}")
      endif()
      set(previous "${word}")
    endforeach()
  endforeach()
endforeach()
if(missing)
  list(JOIN missing "\n  " text)
  message(FATAL_ERROR "pages name paths that are not in the repository:\n  ${text}")
endif()
if(checked LESS 10)
  message(FATAL_ERROR "check_readme_paths: only ${checked} paths found in ${DOCUMENTS}")
endif()
message(STATUS "${checked} paths named in ${DOCUMENTS}: all in the repository")
