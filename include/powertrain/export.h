/**
 * @file powertrain/export.h
 * @brief Symbol export macro and the C/C++ linkage guards used by every header.
 *
 * Only declarations marked PT_API are part of the ABI; the library is built
 * with hidden visibility and a linker version script (lib/libpowertrain.map).
 * Anything not declared in a public header is not API.
 */
#ifndef POWERTRAIN_EXPORT_H
#define POWERTRAIN_EXPORT_H

#if defined(_WIN32) && defined(PT_BUILDING_LIBRARY)
#define PT_API __declspec(dllexport)
#elif defined(_WIN32)
#define PT_API __declspec(dllimport)
#elif defined(__GNUC__) && defined(PT_BUILDING_LIBRARY)
#define PT_API __attribute__((visibility("default")))
#else
#define PT_API
#endif

#ifdef __cplusplus
#define PT_BEGIN_DECLS extern "C" {
#define PT_END_DECLS }
#else
#define PT_BEGIN_DECLS
#define PT_END_DECLS
#endif

#endif /* POWERTRAIN_EXPORT_H */
