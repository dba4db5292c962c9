# pathlab_target_glad(TARGET): compiles a GL 3.3 core loader, generated at build time by Debian's
# python3-glad (glad 2), into TARGET. Nothing is vendored: the generated files live in the build tree.
#
# The loader is generated with `--mx` (a GladGLContext struct of function pointers per context instead of
# process-wide globals) and without `--loader`: glad then has no built-in way to find GL (no dlopen of
# libGL) and every function is loaded through the getProcAddress the context owner hands the renderer
# (QOpenGLContext::getProcAddress in the GUI, OSMesaGetProcAddress headless). No extensions are needed.
include_guard(GLOBAL)

# /usr/bin/glad runs Debian's python3 with its glad module; a `python3` found first on PATH (pyenv, venv)
# usually lacks the module, so the script is looked up rather than `python3 -m glad`.
find_program(PATHLAB_GLAD_EXECUTABLE NAMES glad glad2
  HINTS /usr/bin
  DOC "glad 2 loader generator (Debian package python3-glad)")
if(NOT PATHLAB_GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad (the GL loader generator) was not found: install Debian's python3-glad "
    "or set PATHLAB_GLAD_EXECUTABLE")
endif()

function(pathlab_target_glad target)
  set(out ${PROJECT_BINARY_DIR}/generated/glad)
  set(source ${out}/src/gl.c)
  add_custom_command(
    OUTPUT ${source} ${out}/include/glad/gl.h ${out}/include/KHR/khrplatform.h
    # --reproducible: use the gl.xml shipped with the package instead of downloading the latest one.
    COMMAND ${PATHLAB_GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions=
            --out-path ${out} c --mx
    COMMENT "Generating the GL 3.3 core loader with glad"
    VERBATIM)
  target_sources(${target} PRIVATE ${source})
  # Generated code: its warnings are not ours to fix (and would break -Werror builds).
  set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "-w")
  target_include_directories(${target} SYSTEM PRIVATE $<BUILD_INTERFACE:${out}/include>)
endfunction()
