#pragma once
// Internal: the GL API as seen by the drawing code (glad2 loader generated at build time).
// Never include GL/gl.h or GL/osmesa.h next to this.
#include <glad/gl.h>
