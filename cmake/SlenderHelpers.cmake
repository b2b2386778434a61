# Shared build settings and the module helper.

set(SLENDER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

add_library(slender_build_options INTERFACE)
target_compile_options(slender_build_options INTERFACE ${SLENDER_WARNINGS})
if(SLENDER_SANITIZE)
  target_compile_options(slender_build_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(slender_build_options INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS slender_build_options EXPORT slenderTargets)

set(SLENDER_MODULE_TARGETS "" CACHE INTERNAL "")

# slender_add_module(<name> DEPS <public deps> PRIVATE_DEPS <private deps>)
# Builds src/<name>/*.cpp into the static library slender_<name>, alias slender::<name>.
function(slender_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target slender_${name})
  add_library(${target} STATIC ${sources})
  add_library(slender::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:slender_build_options>)
  set(SLENDER_MODULE_TARGETS ${SLENDER_MODULE_TARGETS} ${target} CACHE INTERNAL "")
endfunction()
