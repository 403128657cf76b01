# --- reproduce: the plan of experiments, the job runner, the report ---
motiongen_library(motiongen_reproduce
  SOURCES reproduce.cpp lock.cpp plan.cpp job_names.cpp runner.cpp time_splits.cpp report.cpp report_nested.cpp report_generator.cpp results.cpp
  PUBLIC motiongen_mocap
  PRIVATE motiongen_eval nlohmann_json::nlohmann_json)

# The commit results.md names: the source tree's HEAD at configure time
# ("unknown" outside a git checkout); a new commit re-runs the configure step.
set(motiongen_source_commit unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short HEAD
                  OUTPUT_VARIABLE commit RESULT_VARIABLE commit_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(commit_rc EQUAL 0 AND commit)
    set(motiongen_source_commit ${commit})
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --absolute-git-dir
                  OUTPUT_VARIABLE git_dir RESULT_VARIABLE git_dir_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_dir_rc EQUAL 0 AND EXISTS ${git_dir}/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_dir}/HEAD)
    file(READ ${git_dir}/HEAD head)
    if(head MATCHES "^ref: ([^\n]+)")
      if(EXISTS ${git_dir}/${CMAKE_MATCH_1})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_dir}/${CMAKE_MATCH_1})
      endif()
    endif()
  endif()
endif()
set_source_files_properties(results.cpp PROPERTIES COMPILE_DEFINITIONS MOTIONGEN_SOURCE_COMMIT="${motiongen_source_commit}")
