/* dispersion.c - the wavelength bands of dispersion: what share of red, green and
 * blue each carries, and the index of refraction of a glass in each. */
#include "shade.h"

/* The linear sRGB colour of each band, 400-450, 450-500, ... 650-700 nm, as
 * k / 65536: the CIE 1931 colour-matching functions (the multi-lobe Gaussian fit
 * of Wyman, Sloan and Shirley, JCGT 2013) turned to linear sRGB, negative parts
 * dropped, integrated over the band, and each channel scaled so that its six
 * shares add up to exactly 1: white light split into bands and joined again is
 * white, in every number type.  (Computed once; the integers are the result.) */
#define SHARE(k) FX_CONST((double)(k) / 65536.0)
static const fx_vec3 band_share[FXRT_BANDS] = {
    {SHARE(2683), SHARE(0), SHARE(31552)},     /* violet */
    {SHARE(328), SHARE(5159), SHARE(33053)},   /* blue */
    {SHARE(0), SHARE(35498), SHARE(931)},      /* green */
    {SHARE(24014), SHARE(24498), SHARE(0)},    /* yellow */
    {SHARE(34402), SHARE(357), SHARE(0)},      /* orange */
    {SHARE(4109), SHARE(24), SHARE(0)},        /* deep red */
};

fx_vec3 fxrt__band_share(uint32_t band)
{
    return band_share[band - 1];
}

/* Wavelengths in micrometres: the d, F and C Fraunhofer lines that define the
 * Abbe number V = (n_d - 1) / (n_F - n_C), and the bands' range. */
#define LAMBDA_D 0.5876
#define LAMBDA_F 0.4861
#define LAMBDA_C 0.6563
#define BAND_FIRST 0.400
#define BAND_WIDTH (0.300 / FXRT_BANDS)

fx_real fxrt__band_ior(fx_real ior, fx_real abbe, uint32_t band, fx_real u)
{
    /* Cauchy: n = A + B / lambda^2.  Through n_d and V:
     * n(lambda) = n_d + (n_d - 1) / V x (1/lambda^2 - 1/lambda_d^2) / (1/lambda_F^2 - 1/lambda_C^2) */
    fx_real lambda = fx_add(FX_CONST(BAND_FIRST), fx_mul(fx_add(fx_from_int((int32_t)band - 1), u),
                                                        FX_CONST(BAND_WIDTH)));
    fx_real inverse_square = fx_div(FX_ONE, fx_mul(lambda, lambda));
    fx_real shape = fx_mul(fx_sub(inverse_square, FX_CONST(1.0 / (LAMBDA_D * LAMBDA_D))),
                           FX_CONST(1.0 / (1.0 / (LAMBDA_F * LAMBDA_F) - 1.0 / (LAMBDA_C * LAMBDA_C))));
    return fx_add(ior, fx_mul(fx_div(fx_sub(ior, FX_ONE), abbe), shape));
}
