package org.leversc.fiji.params;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;

/**
 * Everything a figure shows, as one immutable value: the image (with where it came from), the view,
 * render and UI parameters (SPEC §5), and the version the {@link FigureModel} gave it when it was
 * committed. Every {@code with…} method validates what it changes and returns a new state, so a
 * state is valid by construction and an update built from them is refused whole or taken whole.
 */
public final class FigureState {

  private final long version;
  private final Volume volume;
  private final int[][] levelDims; // multiresolution: [X, Y, Z] per level; null in core
  private final ImageLink link;
  private final ViewParams view;
  private final List<ChannelParams> render;
  private final UiParams ui;

  /**
   * Where the image shown came from, for those who follow it (a Fiji window moves its ImagePlus to
   * the clicked slice): a title for the window and the source object itself. A new image from
   * anywhere else replaces the link, so nothing keeps following an image that is no longer shown.
   *
   * @param title the image's title, or null (the figure's own title is shown)
   * @param source the object the image was read from (e.g. an ImagePlus), or null
   */
  public record ImageLink(String title, Object source) {
    /** No title, no source: an image sent over HTTP. */
    public static final ImageLink NONE = new ImageLink(null, null);
  }

  private FigureState(
      long version,
      Volume volume,
      int[][] levelDims,
      ImageLink link,
      ViewParams view,
      List<ChannelParams> render,
      UiParams ui) {
    this.version = version;
    this.volume = volume;
    this.levelDims = levelDims;
    this.link = link;
    this.view = view;
    this.render = List.copyOf(render);
    this.ui = ui;
  }

  /** The state of a figure that shows no image yet: no channels, one time point. */
  public static FigureState empty() {
    return new FigureState(
        0,
        null,
        null,
        ImageLink.NONE,
        ViewParams.defaults(new double[3]),
        List.of(),
        UiParams.defaults());
  }

  /** The state of a figure showing {@code volume} with its default parameters. */
  public static FigureState of(Volume volume) {
    return empty().withImage(volume, ImageLink.NONE);
  }

  /** The number the model gave this state; it grows by one with every committed change. */
  public long version() {
    return version;
  }

  /** The image shown, or null while the figure is empty. */
  public Volume volume() {
    return volume;
  }

  /**
   * Whether the image shown is multiresolution (SPEC §2a): {@link #volume()} is its coarsest level
   * and finer bricks are drawn over it. The image itself, which owns loaders and caches, is held by
   * the figure; the state holds only its levels.
   */
  public boolean isMultiResolution() {
    return levelDims != null;
  }

  /** Resolution levels of the image shown: the multiresolution image's, else 1. */
  public int levels() {
    return levelDims == null ? 1 : levelDims.length;
  }

  /**
   * [X, Y, Z] of each level of a multiresolution image, finest first (copies); null for an in-core
   * image.
   */
  public List<int[]> resolutionLevels() {
    if (levelDims == null) {
      return null;
    }
    List<int[]> out = new ArrayList<>(levelDims.length);
    for (int[] d : levelDims) {
      out.add(d.clone());
    }
    return out;
  }

  /** Where the image came from ({@link ImageLink#NONE} for uploads and empty figures). */
  public ImageLink link() {
    return link;
  }

  public ViewParams view() {
    return view;
  }

  /** One entry per channel, in channel order. */
  public List<ChannelParams> render() {
    return render;
  }

  public UiParams ui() {
    return ui;
  }

  public int channels() {
    return volume == null ? 0 : volume.channels();
  }

  /** Time points of the image (1 while empty). */
  public int frames() {
    return volume == null ? 1 : volume.frames();
  }

  /** The voxel coordinates of the volume's centre (the origin while empty). */
  public double[] centre() {
    return volume == null ? new double[3] : volume.sourceGeometry().centreVoxel().toArray();
  }

  /** Whether the UI element is shown (see {@link UiParams}). */
  public boolean isShown(UiElement e) {
    return ui.isShown(e);
  }

  /**
   * A new image: its channels get their default render parameters; the view keeps rotation, zoom,
   * pan, background, clip mode, sample rate and render mode, moves the plane to the new centre
   * where the grid changed, and clamps the time point; the UI is kept; the link is replaced.
   */
  public FigureState withImage(Volume v, ImageLink newLink) {
    Objects.requireNonNull(v, "volume");
    double[] newCentre = v.sourceGeometry().centreVoxel().toArray();
    boolean sameGrid = volume != null && Arrays.equals(centre(), newCentre);
    ViewParams nv = sameGrid ? view : view.withPlaneCenter(newCentre);
    nv = nv.withTime(Math.min(nv.time(), v.frames() - 1));
    return new FigureState(
        version, v, null, newLink == null ? ImageLink.NONE : newLink, nv, defaultChannels(v), ui);
  }

  /**
   * A new multiresolution image, as {@link #withImage} shows its coarsest level {@code coarsest}; a
   * fixed {@code level} the new image does not have becomes "auto".
   *
   * @param levels [X, Y, Z] of each level, finest first (level 0 is {@code coarsest}'s source grid)
   */
  public FigureState withImage(Volume coarsest, ImageLink newLink, List<int[]> levels) {
    if (levels.isEmpty()) {
      throw new IllegalArgumentException("a multiresolution image needs at least one level");
    }
    int[][] dims = new int[levels.size()][];
    for (int l = 0; l < dims.length; l++) {
      if (levels.get(l).length != 3) {
        throw new IllegalArgumentException("level " + l + " needs [X, Y, Z]");
      }
      dims[l] = levels.get(l).clone();
    }
    FigureState s = withImage(coarsest, newLink);
    ViewParams nv = s.view.level() >= dims.length ? s.view.withLevel(-1) : s.view;
    return new FigureState(version, s.volume, dims, s.link, nv, s.render, ui);
  }

  /**
   * The same image with new voxel data (a time point replaced): the same grid, channels and time
   * points, so the link, view and render parameters stay.
   */
  public FigureState withVolumeData(Volume v) {
    if (volume == null
        || v.channels() != volume.channels()
        || v.frames() != volume.frames()
        || !Arrays.equals(v.sourceGeometry().dims(), volume.sourceGeometry().dims())) {
      throw new IllegalArgumentException("new voxel data must have the shape of the image shown");
    }
    if (levelDims != null) {
      throw new IllegalArgumentException(
          "the image shown is multiresolution; its time points cannot be replaced one at a time");
    }
    return new FigureState(version, v, null, link, view, render, ui);
  }

  /**
   * @throws InvalidParameterException naming the first bad field; nothing changes
   */
  public FigureState withView(ViewParams v) {
    v.validate(frames());
    if (v.level() >= levels()) {
      throw new InvalidParameterException(
          "viewParams.level",
          "must be \"auto\" or a level from 0 to " + (levels() - 1) + ", got " + v.level());
    }
    return new FigureState(version, volume, levelDims, link, v, render, ui);
  }

  /**
   * All channels' render parameters; the list must hold one entry per channel.
   *
   * @throws InvalidParameterException naming the first bad field; nothing changes
   */
  public FigureState withRender(List<ChannelParams> channelParams) {
    if (channelParams.size() != channels()) {
      throw new InvalidParameterException(
          "renderParams",
          "has " + channelParams.size() + " entries, the image has " + channels() + " channels");
    }
    for (int i = 0; i < channelParams.size(); i++) {
      channelParams.get(i).validate(i);
    }
    return new FigureState(version, volume, levelDims, link, view, channelParams, ui);
  }

  /** One channel's render parameters (0-based index). */
  public FigureState withChannel(int index, ChannelParams c) {
    if (index < 0 || index >= channels()) {
      throw new InvalidParameterException(
          "renderParams", "no channel " + index + " (the image has " + channels() + ")");
    }
    List<ChannelParams> next = new ArrayList<>(render);
    next.set(index, c);
    return withRender(next);
  }

  public FigureState withUi(UiParams u) {
    return new FigureState(
        version, volume, levelDims, link, view, render, Objects.requireNonNull(u, "ui"));
  }

  /** The default camera and plane; background, clip, sample rate, time and render mode kept. */
  public FigureState withViewReset() {
    ViewParams d = ViewParams.defaults(centre());
    return withView(
        d.withBgColor(view.bgColor())
            .withClipMode(view.clipMode())
            .withSampleRate(view.sampleRate())
            .withTime(view.time())
            .withRenderMode(view.renderMode())
            .withLevel(view.level()));
  }

  /** This state as committed with a version (for the model only). */
  FigureState withVersion(long v) {
    return new FigureState(v, volume, levelDims, link, view, render, ui);
  }

  /** Whether two states show the same thing (versions aside). */
  boolean sameContent(FigureState o) {
    return volume == o.volume
        && Arrays.deepEquals(levelDims, o.levelDims)
        && link.equals(o.link)
        && view.equals(o.view)
        && render.equals(o.render)
        && ui.equals(o.ui);
  }

  /**
   * Default render parameters: medium 0.5, visible, opacity, levels and colour from the data (the
   * source's, or the first look's, SPEC §2).
   */
  private static List<ChannelParams> defaultChannels(Volume v) {
    List<ChannelParams> out = new ArrayList<>();
    for (ChannelInfo ci : v.channelInfo()) {
      ChannelParams p =
          new ChannelParams(ci.alpha(), ci.dark(), 0.5, ci.bright(), ci.color(), true);
      if (ci.lut() != null) {
        p = p.withLut(ci.lut());
      }
      // Label surfaces are drawn opaque by default, whatever opacity suits intensities.
      out.add(ci.labels() ? p.withLabels(true).withAlpha(1) : p);
    }
    return out;
  }

  @Override
  public String toString() {
    return "FigureState[v" + version + ", " + channels() + " channels, " + view + "]";
  }
}
