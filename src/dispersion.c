/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* dispersion.c - the wavelength bands of dispersion: what share of red, green and
 * blue each carries, and the index of refraction of a glass in each. */
#include <string.h> /* memcpy: FXRT_FLASH_COPY's default */

#include "shade.h"

#if FXRT_DISPERSION /* else nothing calls them: fxrt_scene_check refuses an Abbe number */

/* The linear sRGB colour of each band, 400-450, 450-500, ... 650-700 nm, as
 * k / 65536: the CIE 1931 colour-matching functions (the multi-lobe Gaussian fit
 * of Wyman, Sloan and Shirley, JCGT 2013) turned to linear sRGB, negative parts
 * dropped, integrated over the band, and each channel scaled so that its six
 * shares add up to exactly 1: white light split into bands and joined again is
 * white, in every number type.  (Computed once; the integers are the result.) */
#define SHARE(k) FX_CONST((double)(k) / 65536.0)
static const fx_vec3 FXRT_FLASH band_share[FXRT_BANDS] = {
    {SHARE(2683), SHARE(0), SHARE(31552)},     /* violet */
    {SHARE(328), SHARE(5159), SHARE(33053)},   /* blue */
    {SHARE(0), SHARE(35498), SHARE(931)},      /* green */
    {SHARE(24014), SHARE(24498), SHARE(0)},    /* yellow */
    {SHARE(34402), SHARE(357), SHARE(0)},      /* orange */
    {SHARE(4109), SHARE(24), SHARE(0)},        /* deep red */
};

fx_vec3 fxrt__band_share(uint32_t band)
{
    fx_vec3 share;
    FXRT_FLASH_COPY(&share, &band_share[band - 1], sizeof share);
    return share;
}

/* Each band refracts at its centre wavelength, 425, 475, ... 675 nm: a ray per
 * band, each bent by its own index.  (A random wavelength within the band would
 * blur the six copies of an edge into one spectrum, but only with many samples
 * per pixel; with a few it is noise.)  By Cauchy's n = A + B / lambda^2, through
 * n_d and the Abbe number V = (n_d - 1) / (n_F - n_C):
 *     n = n_d + (n_d - 1) / V x shape,
 *     shape = (1/lambda^2 - 1/lambda_d^2) / (1/lambda_F^2 - 1/lambda_C^2)
 * with the d, F and C Fraunhofer lines at 587.6, 486.1 and 656.3 nm. */
#define INVERSE_SQUARE(nm) (1.0 / ((nm) * (nm) * 1e-6))
#define SHAPE(nm)                                                                                  \
    FX_CONST((INVERSE_SQUARE(nm) - INVERSE_SQUARE(587.6)) / (INVERSE_SQUARE(486.1) - INVERSE_SQUARE(656.3)))
static const fx_real FXRT_FLASH band_shape[FXRT_BANDS] = {SHAPE(425.0), SHAPE(475.0), SHAPE(525.0),
                                                          SHAPE(575.0), SHAPE(625.0), SHAPE(675.0)};

fx_real fxrt__band_ior(fx_real ior, fx_real abbe, uint32_t band)
{
    fx_real shape;
    FXRT_FLASH_COPY(&shape, &band_shape[band - 1], sizeof shape);
    return fx_add(ior, fx_mul(fx_div(fx_sub(ior, FX_ONE), abbe), shape));
}

#endif
