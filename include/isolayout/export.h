/*
 * isolayout/export.h - ISO_API marks the library's public symbols.
 * The library is built with hidden default visibility, so only functions
 * declared with ISO_API in include/isolayout/ are exported.
 */
#ifndef ISOLAYOUT_EXPORT_H
#define ISOLAYOUT_EXPORT_H

#if defined(__GNUC__) && !defined(ISOLAYOUT_STATIC_NO_VISIBILITY)
#define ISO_API __attribute__((visibility("default")))
#else
#define ISO_API
#endif

#if defined(__GNUC__)
#define ISO_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define ISO_PRINTF(fmt, args)
#endif

#endif
