include(GNUInstallDirs)
# Shared settings for bioloc's own targets: warnings (as errors with BIOLOC_WARNINGS_AS_ERRORS).
function(bioloc_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
  if(BIOLOC_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# bioloc_add_library(<name> <folder> <export name>): a library from <folder>/src/*.cpp with
# public headers in <folder>/include, exported as bioloc::<export name>. C++20 is a
# requirement of its interface, so consumers compile with it too.
function(bioloc_add_library name folder export_name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/src/*.cpp)
  add_library(${name} ${sources})
  add_library(bioloc::${export_name} ALIAS ${name})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${folder}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF
                                           EXPORT_NAME ${export_name}
                                           VERSION ${PROJECT_VERSION} SOVERSION 0)
  if(BUILD_SHARED_LIBS)
    # Without it GCC assumes a shared library's functions may be interposed and stops
    # inlining them into their callers in the same library: the hot loops would pay.
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  bioloc_set_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY BIOLOC_LIBRARIES ${name})
endfunction()
