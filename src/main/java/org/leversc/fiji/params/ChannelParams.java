package org.leversc.fiji.params;

import java.util.Arrays;
import org.leversc.fiji.math.ColorMap;

/**
 * The render parameters of one channel (SPEC §5), immutable.
 *
 * @param alpha channel opacity in [0, 1]
 * @param dark transfer-function start in [0, 1]
 * @param medium intensity at the midpoint in [0, 1]
 * @param bright transfer-function end in [dark, 1]
 * @param color RGB in [0, 1] (wire name {@code color_})
 * @param visible whether the channel is shown
 * @param lut the colour map (SPEC §4; {@link ColorMap#SOLID_MAP}: {@code color} throughout)
 * @param gamma the power the transfer function's output is raised to, &gt; 0
 * @param labels whether the values are label ids drawn as surfaces (SPEC §4 "Label channels")
 * @param hiddenLabels ids of a label channel not drawn (sorted, distinct)
 * @param soloLabel the one id of a label channel drawn, or null for all
 */
public record ChannelParams(
    double alpha,
    double dark,
    double medium,
    double bright,
    double[] color,
    boolean visible,
    ColorMap lut,
    double gamma,
    boolean labels,
    int[] hiddenLabels,
    Integer soloLabel) {

  public ChannelParams {
    color = color.clone();
    lut = lut == null ? ColorMap.SOLID_MAP : lut;
    hiddenLabels =
        hiddenLabels == null
            ? new int[0]
            : Arrays.stream(hiddenLabels).sorted().distinct().toArray();
  }

  /** An intensity channel with the solid colour map and gamma 1. */
  public ChannelParams(
      double alpha, double dark, double medium, double bright, double[] color, boolean visible) {
    this(alpha, dark, medium, bright, color, visible, ColorMap.SOLID_MAP, 1, false, null, null);
  }

  @Override
  public double[] color() {
    return color.clone();
  }

  @Override
  public int[] hiddenLabels() {
    return hiddenLabels.clone();
  }

  /** The same channel with another opacity. */
  public ChannelParams withAlpha(double a) {
    return edit(e -> e.alpha = a);
  }

  /** The same channel with another transfer function (dark, medium, bright). */
  public ChannelParams withLevels(double d, double m, double b) {
    return edit(
        e -> {
          e.dark = d;
          e.medium = m;
          e.bright = b;
        });
  }

  /** The same channel in another colour. */
  public ChannelParams withColor(double[] rgb) {
    return edit(e -> e.color = rgb);
  }

  /** The same channel shown or hidden. */
  public ChannelParams withVisible(boolean v) {
    return edit(e -> e.visible = v);
  }

  /** The same channel with another colour map. */
  public ChannelParams withLut(ColorMap map) {
    return edit(e -> e.lut = map);
  }

  /** The same channel with another gamma. */
  public ChannelParams withGamma(double g) {
    return edit(e -> e.gamma = g);
  }

  /** The same channel as label ids or as intensities. */
  public ChannelParams withLabels(boolean l) {
    return edit(e -> e.labels = l);
  }

  /** The same label channel with other ids hidden. */
  public ChannelParams withHiddenLabels(int[] ids) {
    return edit(e -> e.hiddenLabels = ids);
  }

  /** The same label channel drawing only one id, or all (null). */
  public ChannelParams withSoloLabel(Integer id) {
    return edit(e -> e.soloLabel = id);
  }

  /** This channel's fields, to change some: each wither sets what it changes, once. */
  private static final class Edit {
    double alpha;
    double dark;
    double medium;
    double bright;
    double[] color;
    boolean visible;
    ColorMap lut;
    double gamma;
    boolean labels;
    int[] hiddenLabels;
    Integer soloLabel;
  }

  private ChannelParams edit(java.util.function.Consumer<Edit> change) {
    Edit e = new Edit();
    e.alpha = alpha;
    e.dark = dark;
    e.medium = medium;
    e.bright = bright;
    e.color = color;
    e.visible = visible;
    e.lut = lut;
    e.gamma = gamma;
    e.labels = labels;
    e.hiddenLabels = hiddenLabels;
    e.soloLabel = soloLabel;
    change.accept(e);
    return new ChannelParams(
        e.alpha,
        e.dark,
        e.medium,
        e.bright,
        e.color,
        e.visible,
        e.lut,
        e.gamma,
        e.labels,
        e.hiddenLabels,
        e.soloLabel);
  }

  /** Whether a label channel draws this id: not 0, not hidden, and the solo id if there is one. */
  public boolean showsLabel(long id) {
    return id != 0
        && (soloLabel == null || soloLabel == id)
        && (id < Integer.MIN_VALUE
            || id > Integer.MAX_VALUE
            || Arrays.binarySearch(hiddenLabels, (int) id) < 0);
  }

  /**
   * Whether the intensity path can skip colour maps and gamma for this channel: the solid map at
   * gamma 1, or a label channel (which has neither).
   */
  public boolean plainShading() {
    return labels || (lut.isSolid() && gamma == 1);
  }

  /** The opacity the renderers use: alpha, or 0 for a hidden channel. */
  public double effectiveAlpha() {
    return visible ? alpha : 0;
  }

  /**
   * @throws InvalidParameterException naming the bad field of {@code renderParams[index]}
   */
  public void validate(int index) {
    String p = "renderParams[" + index + "].";
    unit(p + "alpha", alpha);
    unit(p + "dark", dark);
    unit(p + "medium", medium);
    unit(p + "bright", bright);
    if (dark > bright) {
      throw new InvalidParameterException(
          p + "dark", "must not exceed bright (" + bright + "), got " + dark);
    }
    ViewParams.requireUnit(p + "color_", color, 3);
    if (!(gamma > 0 && gamma < Double.POSITIVE_INFINITY)) {
      throw new InvalidParameterException(p + "gamma", "must be a number > 0, got " + gamma);
    }
  }

  private static void unit(String field, double v) {
    if (!(v >= 0 && v <= 1)) {
      throw new InvalidParameterException(field, "must be in [0, 1], got " + v);
    }
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof ChannelParams c
        && alpha == c.alpha
        && dark == c.dark
        && medium == c.medium
        && bright == c.bright
        && Arrays.equals(color, c.color)
        && visible == c.visible
        && lut.equals(c.lut)
        && gamma == c.gamma
        && labels == c.labels
        && Arrays.equals(hiddenLabels, c.hiddenLabels)
        && java.util.Objects.equals(soloLabel, c.soloLabel);
  }

  @Override
  public int hashCode() {
    return Double.hashCode(alpha) * 31 + Double.hashCode(dark) * 7 + Arrays.hashCode(color);
  }

  @Override
  public String toString() {
    return "ChannelParams[alpha="
        + alpha
        + ", dark="
        + dark
        + ", medium="
        + medium
        + ", bright="
        + bright
        + ", color="
        + Arrays.toString(color)
        + ", visible="
        + visible
        + ", lut="
        + lut
        + ", gamma="
        + gamma
        + ", labels="
        + labels
        + ", hiddenLabels="
        + Arrays.toString(hiddenLabels)
        + ", soloLabel="
        + soloLabel
        + "]";
  }
}
