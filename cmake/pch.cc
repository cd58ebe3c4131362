// The translation unit that the shared precompiled headers are built for (CMakeLists.txt).
