# The linker. GNU ld takes about eight times as long as lld to link one studio test binary
# (2.6 s against 0.33 s of CPU), and the suite links some forty binaries in each build.
option(MVREID_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(MVREID_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld MVREID_HAVE_LLD)
  if(MVREID_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
