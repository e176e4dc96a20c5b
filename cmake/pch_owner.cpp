// The precompiled headers of cmake/PrecompiledHeaders.cmake are built as part of this empty source.
