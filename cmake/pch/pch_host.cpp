// Translation unit that hosts the shared precompiled headers (cmake/glidekit_pch.cmake): the
// PCH is built with this file's flags and reused by every target that names it in REUSE_FROM.
