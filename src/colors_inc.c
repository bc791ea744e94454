/* colors_inc.c - the named colours of POV-Ray 3.7's colors.inc, as data.
 * Generated once from the colour values in that file; scanray has no
 * macro language, so #include "colors.inc" makes these names visible.
 *
 * Kept small for boards: the names are one string ("Aquamarine\0BakersChoc
 * \0..."), each colour 8 bytes: red, green and blue as colors.inc's decimals
 * in millionths (20 bits each, 1.0 = 1000000) and the filter bit. A value is
 * turned into an sr_real by sr_real_from_decimal, the parser's own conversion
 * of a literal, so a colour is exactly what colors.inc's text would give
 * (and what SR_R() of the same decimal gives, in both maths).
 * SR_ENABLE_COLORS_INC=0 compiles the table out. */
#include "colors_inc.h"
#include "real.h"
#include "util.h"

#if SR_ENABLE_COLORS_INC

/* X(name, red, green, blue, filter): colors.inc's values in millionths;
 * filter is 1 for Clear (rgbf 1), outside the subset otherwise */
#define SR_COLORS_INC(X) \
    X(Aquamarine,         439216,  858824,  576471, 0) \
    X(BakersChoc,         360000,  200000,   90000, 0) \
    X(Black,                   0,       0,       0, 0) \
    X(Blue,                    0,       0, 1000000, 0) \
    X(BlueViolet,         623520,  372549,  623529, 0) \
    X(Brass,              710000,  650000,  260000, 0) \
    X(BrightGold,         850000,  850000,  100000, 0) \
    X(Bronze,             550000,  470000,  140000, 0) \
    X(Bronze2,            650000,  490000,  240000, 0) \
    X(Brown,              647059,  164706,  164706, 0) \
    X(CadetBlue,          372549,  623529,  623529, 0) \
    X(Clear,             1000000, 1000000, 1000000, 1) \
    X(CoolCopper,         850000,  530000,  100000, 0) \
    X(Copper,             720000,  450000,  200000, 0) \
    X(Coral,             1000000,  498039,       0, 0) \
    X(CornflowerBlue,     258824,  258824,  435294, 0) \
    X(Cyan,                    0, 1000000, 1000000, 0) \
    X(DarkBrown,          360000,  250000,  200000, 0) \
    X(DarkGreen,          184314,  309804,  184314, 0) \
    X(DarkOliveGreen,     309804,  309804,  184314, 0) \
    X(DarkOrchid,         600000,  196078,  800000, 0) \
    X(DarkPurple,         530000,  120000,  470000, 0) \
    X(DarkSlateBlue,      119608,  137255,  556863, 0) \
    X(DarkSlateGray,      184314,  309804,  309804, 0) \
    X(DarkSlateGrey,      184314,  309804,  309804, 0) \
    X(DarkTan,            590000,  410000,  310000, 0) \
    X(DarkTurquoise,      439216,  576471,  858824, 0) \
    X(DarkWood,           520000,  370000,  260000, 0) \
    X(DimGray,            329412,  329412,  329412, 0) \
    X(DimGrey,            329412,  329412,  329412, 0) \
    X(DkGreenCopper,      290000,  460000,  430000, 0) \
    X(DustyRose,          520000,  390000,  390000, 0) \
    X(Feldspar,           820000,  570000,  460000, 0) \
    X(Firebrick,          556863,  137255,  137255, 0) \
    X(Flesh,              960000,  800000,  690000, 0) \
    X(ForestGreen,        137255,  556863,  137255, 0) \
    X(Gold,               800000,  498039,  196078, 0) \
    X(Goldenrod,          858824,  858824,  439216, 0) \
    X(Gray,               752941,  752941,  752941, 0) \
    X(Gray05,              50000,   50000,   50000, 0) \
    X(Gray10,             100000,  100000,  100000, 0) \
    X(Gray15,             150000,  150000,  150000, 0) \
    X(Gray20,             200000,  200000,  200000, 0) \
    X(Gray25,             250000,  250000,  250000, 0) \
    X(Gray30,             300000,  300000,  300000, 0) \
    X(Gray35,             350000,  350000,  350000, 0) \
    X(Gray40,             400000,  400000,  400000, 0) \
    X(Gray45,             450000,  450000,  450000, 0) \
    X(Gray50,             500000,  500000,  500000, 0) \
    X(Gray55,             550000,  550000,  550000, 0) \
    X(Gray60,             600000,  600000,  600000, 0) \
    X(Gray65,             650000,  650000,  650000, 0) \
    X(Gray70,             700000,  700000,  700000, 0) \
    X(Gray75,             750000,  750000,  750000, 0) \
    X(Gray80,             800000,  800000,  800000, 0) \
    X(Gray85,             850000,  850000,  850000, 0) \
    X(Gray90,             900000,  900000,  900000, 0) \
    X(Gray95,             950000,  950000,  950000, 0) \
    X(Green,                   0, 1000000,       0, 0) \
    X(GreenCopper,        320000,  490000,  460000, 0) \
    X(GreenYellow,        576471,  858824,  439216, 0) \
    X(Grey,               752941,  752941,  752941, 0) \
    X(HuntersGreen,       130000,  370000,  310000, 0) \
    X(IndianRed,          309804,  184314,  184314, 0) \
    X(Khaki,              623529,  623529,  372549, 0) \
    X(LightBlue,          749020,  847059,  847059, 0) \
    X(LightGray,          658824,  658824,  658824, 0) \
    X(LightGrey,          658824,  658824,  658824, 0) \
    X(LightSteelBlue,     560784,  560784,  737255, 0) \
    X(LightWood,          910000,  760000,  650000, 0) \
    X(Light_Purple,       870000,  580000,  980000, 0) \
    X(LimeGreen,          196078,  800000,  196078, 0) \
    X(Magenta,           1000000,       0, 1000000, 0) \
    X(MandarinOrange,     890000,  470000,  200000, 0) \
    X(Maroon,             556863,  137255,  419608, 0) \
    X(Med_Purple,         730000,  160000,  960000, 0) \
    X(MediumAquamarine,   196078,  800000,  600000, 0) \
    X(MediumBlue,         196078,  196078,  800000, 0) \
    X(MediumForestGreen,  419608,  556863,  137255, 0) \
    X(MediumGoldenrod,    917647,  917647,  678431, 0) \
    X(MediumOrchid,       576471,  439216,  858824, 0) \
    X(MediumSeaGreen,     258824,  435294,  258824, 0) \
    X(MediumSlateBlue,    498039,       0, 1000000, 0) \
    X(MediumSpringGreen,  498039, 1000000,       0, 0) \
    X(MediumTurquoise,    439216,  858824,  858824, 0) \
    X(MediumVioletRed,    858824,  439216,  576471, 0) \
    X(MediumWood,         650000,  500000,  390000, 0) \
    X(Mica,                    0,       0,       0, 0) \
    X(MidnightBlue,       184314,  184314,  309804, 0) \
    X(Navy,               137255,  137255,  556863, 0) \
    X(NavyBlue,           137255,  137255,  556863, 0) \
    X(NeonBlue,           300000,  300000, 1000000, 0) \
    X(NeonPink,          1000000,  430000,  780000, 0) \
    X(NewMidnightBlue,         0,       0,  610000, 0) \
    X(NewTan,             920000,  780000,  620000, 0) \
    X(OldGold,            810000,  710000,  230000, 0) \
    X(Orange,            1000000,  500000,       0, 0) \
    X(OrangeRed,         1000000,  250000,       0, 0) \
    X(Orchid,             858824,  439216,  858824, 0) \
    X(PaleGreen,          560784,  737255,  560784, 0) \
    X(Pink,               737255,  560784,  560784, 0) \
    X(Plum,               917647,  678431,  917647, 0) \
    X(Quartz,             850000,  850000,  950000, 0) \
    X(Red,               1000000,       0,       0, 0) \
    X(RichBlue,           350000,  350000,  670000, 0) \
    X(Salmon,             435294,  258824,  258824, 0) \
    X(Scarlet,            550000,   90000,   90000, 0) \
    X(SeaGreen,           137255,  556863,  419608, 0) \
    X(SemiSweetChoc,      420000,  260000,  150000, 0) \
    X(Sienna,             556863,  419608,  137255, 0) \
    X(Silver,             900000,  910000,  980000, 0) \
    X(SkyBlue,            196078,  600000,  800000, 0) \
    X(SlateBlue,               0,  498039, 1000000, 0) \
    X(SpicyPink,         1000000,  110000,  680000, 0) \
    X(SpringGreen,             0, 1000000,  498039, 0) \
    X(SteelBlue,          137255,  419608,  556863, 0) \
    X(SummerSky,          220000,  690000,  870000, 0) \
    X(Tan,                858824,  576471,  439216, 0) \
    X(Thistle,            847059,  749020,  847059, 0) \
    X(Turquoise,          678431,  917647,  917647, 0) \
    X(VLightGray,         800000,  800000,  800000, 0) \
    X(VLightGrey,         800000,  800000,  800000, 0) \
    X(VeryDarkBrown,      350000,  160000,  140000, 0) \
    X(Very_Light_Purple,  940000,  810000,  990000, 0) \
    X(Violet,             309804,  184314,  309804, 0) \
    X(VioletRed,          800000,  196078,  600000, 0) \
    X(Wheat,              847059,  847059,  749020, 0) \
    X(White,             1000000, 1000000, 1000000, 0) \
    X(Yellow,            1000000, 1000000,       0, 0) \
    X(YellowGreen,        600000,  800000,  196078, 0)

/* three 20-bit channels and the filter bit in two words */
typedef struct sr_packed_colour {
    uint32_t lo;     /* red | green's low 12 bits << 20 */
    uint32_t hi;     /* green's high 8 bits | blue << 8 | filter << 28 */
} sr_packed_colour;

#define SR_COLOUR_PACK(name, r, g, b, f) \
    { (uint32_t)(r) | ((uint32_t)(g) & 0xfffu) << 20, (uint32_t)(g) >> 12 | (uint32_t)(b) << 8 | (uint32_t)(f) << 28 },
#define SR_COLOUR_NAME(name, r, g, b, f) #name "\0"

static const sr_packed_colour sr_colour_values[] = { SR_COLORS_INC(SR_COLOUR_PACK) };
static const char sr_colour_names[] = SR_COLORS_INC(SR_COLOUR_NAME);

static sr_real sr_colour_channel(uint32_t millionths)
{
    sr_real v = 0;
    (void)sr_real_from_decimal(millionths, -6, &v);   /* <= 1: always in range */
    return v;
}

int sr_colors_inc_find(const char *name, size_t len, sr_real rgbf[4])
{
    const char *s = sr_colour_names;
    size_t i;
    for (i = 0; i < sizeof sr_colour_values / sizeof sr_colour_values[0]; i++) {
        if (sr_streq_n(name, len, s)) {
            uint32_t lo = sr_colour_values[i].lo, hi = sr_colour_values[i].hi;
            rgbf[0] = sr_colour_channel(lo & 0xfffffu);
            rgbf[1] = sr_colour_channel(lo >> 20 | (hi & 0xffu) << 12);
            rgbf[2] = sr_colour_channel((hi >> 8) & 0xfffffu);
            rgbf[3] = sr_from_int((int32_t)(hi >> 28));
            return 1;
        }
        s += sr_strlen(s) + 1;
    }
    return 0;
}

#endif
