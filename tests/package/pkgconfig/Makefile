# A consumer of an installed isolayout through pkg-config:
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig make -C tests/package/pkgconfig O=BUILDDIR
CC ?= cc
O ?= .
$(O)/consumer_pkgconfig: ../consumer.c
	$(CC) -o $@ $< $$(pkg-config --cflags --libs isolayout) -lm
