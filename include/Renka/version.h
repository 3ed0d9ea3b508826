// The version of the library and its tools (the CMake project reads it from here).
#ifndef RENKA_VERSION_H
#define RENKA_VERSION_H

#define RENKA_VERSION_MAJOR 0
#define RENKA_VERSION_MINOR 1
#define RENKA_VERSION_PATCH 0
#define RENKA_VERSION "0.1.0"

#endif
