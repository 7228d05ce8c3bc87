package org.leversc.fiji.math;

import java.util.Locale;
import java.util.Map;

/**
 * The length unit of an image's voxel size (SPEC §2 "Units"): one canonical spelling per unit, so
 * that ImageJ's "micron", OME-NGFF's "micrometer" and a script's "um" all read µm, and labels that
 * move to the metric prefix a length reads best in ("5000 µm" is "5 mm").
 */
public final class LengthUnit {

  /** The default unit of a voxel size nobody named (lbin {@code PhysicalUnit}'s default). */
  public static final String MICROMETRE = "µm";

  /** The unit of an uncalibrated image: lengths are counted in voxels. */
  public static final String VOXELS = "voxels";

  /** Metric units in increasing size, each 1000 times the previous. */
  private static final String[] METRIC = {"pm", "nm", "µm", "mm", "m", "km"};

  private static final Map<String, String> SPELLINGS =
      Map.ofEntries(
          Map.entry("pm", "pm"),
          Map.entry("picometer", "pm"),
          Map.entry("picometre", "pm"),
          Map.entry("nm", "nm"),
          Map.entry("nanometer", "nm"),
          Map.entry("nanometre", "nm"),
          Map.entry("µm", "µm"),
          Map.entry("μm", "µm"), // Greek mu, as some writers type it
          Map.entry("um", "µm"),
          Map.entry("micron", "µm"),
          Map.entry("microns", "µm"),
          Map.entry("micrometer", "µm"),
          Map.entry("micrometre", "µm"),
          Map.entry("micrometers", "µm"),
          Map.entry("micrometres", "µm"),
          Map.entry("mm", "mm"),
          Map.entry("millimeter", "mm"),
          Map.entry("millimetre", "mm"),
          Map.entry("millimeters", "mm"),
          Map.entry("millimetres", "mm"),
          Map.entry("cm", "cm"),
          Map.entry("centimeter", "cm"),
          Map.entry("centimetre", "cm"),
          Map.entry("m", "m"),
          Map.entry("meter", "m"),
          Map.entry("metre", "m"),
          Map.entry("meters", "m"),
          Map.entry("metres", "m"),
          Map.entry("km", "km"),
          Map.entry("kilometer", "km"),
          Map.entry("kilometre", "km"),
          Map.entry("å", "Å"),
          Map.entry("angstrom", "Å"),
          Map.entry("ångström", "Å"),
          Map.entry("pixel", VOXELS),
          Map.entry("pixels", VOXELS),
          Map.entry("px", VOXELS),
          Map.entry("voxel", VOXELS),
          Map.entry("voxels", VOXELS));

  private LengthUnit() {}

  /**
   * The canonical spelling of a unit: µm for "um", "micron", "micrometer" …, {@value #VOXELS} for
   * ImageJ's uncalibrated "pixel", {@value #MICROMETRE} for null or blank; any other name as given
   * (trimmed), so an unusual unit is still shown as its source named it.
   */
  public static String canonical(String unit) {
    if (unit == null || unit.isBlank()) {
      return MICROMETRE;
    }
    String u = unit.trim();
    String known = SPELLINGS.get(u.toLowerCase(Locale.ROOT));
    if (known == null) {
      known = SPELLINGS.get(u);
    }
    return known != null ? known : u;
  }

  /**
   * A length as a scale bar's label: metric lengths move to the prefix that keeps the number in [1,
   * 1000) ("0.2 µm" reads "200 nm", "5000 µm" reads "5 mm"), voxels are counted ("1 voxel", "10
   * voxels"), other units keep their name.
   */
  public static String label(double length, String unit) {
    String u = canonical(unit);
    if (u.equals(VOXELS)) {
      return number(length) + (length == 1 ? " voxel" : " voxels");
    }
    int i = java.util.Arrays.asList(METRIC).indexOf(u);
    if (i >= 0 && length > 0 && Double.isFinite(length)) {
      while (length >= 1000 * (1 - 1e-12) && i < METRIC.length - 1) {
        length /= 1000;
        i++;
      }
      while (length < 1 * (1 - 1e-12) && i > 0) {
        length *= 1000;
        i--;
      }
      u = METRIC[i];
    }
    return number(length) + " " + u;
  }

  /** A number without trailing zeros, to three significant digits. */
  private static String number(double length) {
    double r = Math.rint(length);
    if (length >= 1 && length < 1e7 && Math.abs(length - r) < 1e-9 * Math.max(1, length)) {
      return Long.toString((long) r);
    }
    return new java.math.BigDecimal(length)
        .round(new java.math.MathContext(3))
        .stripTrailingZeros()
        .toPlainString();
  }
}
