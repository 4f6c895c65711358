# Writes generated/build_info.hpp at every build, not only at configure time: the revision is
# the last commit that changed what is compiled into the tools, and "-dirty" means
# uncommitted changes there, as they are when ninja runs (an edit after `cmake` is seen).
# configure_file rewrites the header only when its text changes, so an unchanged tree
# recompiles nothing. Called by the build_info target (CMakeLists.txt) with -D SOURCE_DIR,
# BINARY_DIR, PROJECT_VERSION, CMAKE_CXX_COMPILER_ID, CMAKE_CXX_COMPILER_VERSION,
# FINEPACK_CXX_FLAGS, CMAKE_BUILD_TYPE.
# A commit or an edit elsewhere (docs and READMEs, studies, the SLURM profile) leaves the
# build identity as it is, so it neither rebuilds the tools nor makes their checkpoints
# "written by another build of packsim".
set(paths engine analysis cmake CMakeLists.txt ":(exclude,glob)**/*.md")
execute_process(COMMAND git log -1 --format=%h --abbrev=12 -- ${paths}
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE FINEPACK_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no -- ${paths}
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE dirty
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FINEPACK_GIT_REVISION)
  set(FINEPACK_GIT_REVISION "unknown")
elseif(dirty)
  set(FINEPACK_GIT_REVISION "${FINEPACK_GIT_REVISION}-dirty")
endif()
configure_file(${SOURCE_DIR}/cmake/build_info.hpp.in ${BINARY_DIR}/generated/build_info.hpp @ONLY)
