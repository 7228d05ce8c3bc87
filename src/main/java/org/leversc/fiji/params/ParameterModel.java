package org.leversc.fiji.params;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;

/**
 * The current parameters of one figure, shared by its window and its HTTP API. Every update is
 * validated whole and applied atomically: an invalid one throws {@link InvalidParameterException}
 * and changes nothing. Listeners hear of each accepted change after it is applied, outside the
 * model's lock.
 */
public final class ParameterModel {

  /** Which parameter set changed. */
  public enum Change {
    VIEW,
    RENDER,
    UI
  }

  /** Hears of accepted changes. */
  @FunctionalInterface
  public interface Listener {
    void parametersChanged(Change change);
  }

  /** All three parameter sets as they were at one moment. */
  public record Snapshot(ViewParams view, List<ChannelParams> render, UiParams ui) {}

  private final List<Listener> listeners = new CopyOnWriteArrayList<>();
  private int channels;
  private int frames;
  private double[] centre;
  private ViewParams view;
  private List<ChannelParams> render;
  private UiParams ui;

  /** Defaults for a volume: channel colours and levels from its channel info (SPEC §5). */
  public ParameterModel(Volume volume) {
    this(volume.channelInfo(), volume.frames(), volume.sourceGeometry().centreVoxel().toArray());
  }

  public ParameterModel(List<ChannelInfo> channelInfo, int frames, double[] volumeCentre) {
    this.channels = channelInfo.size();
    this.frames = frames;
    this.centre = volumeCentre.clone();
    this.view = ViewParams.defaults(centre);
    this.render = defaultChannels(channelInfo);
    this.ui = UiParams.defaults();
  }

  /** A model for a figure that shows no image yet: no channels, one time point. */
  public static ParameterModel empty() {
    return new ParameterModel(List.of(), 1, new double[3]);
  }

  /**
   * Adopts a new image: its channels get their default render parameters; the view keeps rotation,
   * zoom, pan, background, clip mode, sample rate and render mode, moves the plane to the new
   * centre where the grid changed, and clamps the time point; the UI is kept. Listeners hear of
   * both the view and the render change.
   */
  public void replaceImage(List<ChannelInfo> channelInfo, int frameCount, double[] volumeCentre) {
    synchronized (this) {
      boolean sameGrid = java.util.Arrays.equals(centre, volumeCentre);
      channels = channelInfo.size();
      frames = frameCount;
      centre = volumeCentre.clone();
      render = defaultChannels(channelInfo);
      ViewParams v = sameGrid ? view : view.withPlaneCenter(centre);
      view = v.withTime(Math.min(v.time(), frames - 1));
    }
    fire(Change.VIEW);
    fire(Change.RENDER);
  }

  /** Adopts a new volume, as {@link #replaceImage}. */
  public void replaceImage(Volume volume) {
    replaceImage(
        volume.channelInfo(), volume.frames(), volume.sourceGeometry().centreVoxel().toArray());
  }

  /** All three parameter sets, consistent with each other. */
  public synchronized Snapshot snapshot() {
    return new Snapshot(view, render, ui);
  }

  /** Default render parameters: opaque, medium 0.5, visible, levels and colour from the data. */
  public static List<ChannelParams> defaultChannels(List<ChannelInfo> info) {
    List<ChannelParams> out = new ArrayList<>();
    for (ChannelInfo ci : info) {
      out.add(new ChannelParams(1, ci.dark(), 0.5, ci.bright(), ci.color(), true));
    }
    return out;
  }

  public synchronized int channels() {
    return channels;
  }

  public synchronized int frames() {
    return frames;
  }

  public synchronized ViewParams view() {
    return view;
  }

  public synchronized List<ChannelParams> render() {
    return render;
  }

  public synchronized UiParams ui() {
    return ui;
  }

  public void addListener(Listener l) {
    listeners.add(l);
  }

  public void removeListener(Listener l) {
    listeners.remove(l);
  }

  /** Replaces the view parameters. */
  public void setView(ViewParams v) {
    synchronized (this) {
      v.validate(frames);
      view = v;
    }
    fire(Change.VIEW);
  }

  /** Replaces all channels' render parameters; the list must hold one entry per channel. */
  public void setRender(List<ChannelParams> channelParams) {
    synchronized (this) {
      if (channelParams.size() != channels) {
        throw new InvalidParameterException(
            "renderParams",
            "has " + channelParams.size() + " entries, the image has " + channels + " channels");
      }
      for (int i = 0; i < channelParams.size(); i++) {
        channelParams.get(i).validate(i);
      }
      render = List.copyOf(channelParams);
    }
    fire(Change.RENDER);
  }

  /** Replaces one channel's render parameters. */
  public void setChannel(int index, ChannelParams c) {
    synchronized (this) {
      List<ChannelParams> next = new ArrayList<>(render);
      next.set(index, c);
      c.validate(index);
      render = List.copyOf(next);
    }
    fire(Change.RENDER);
  }

  public void setUi(UiParams u) {
    synchronized (this) {
      ui = u;
    }
    fire(Change.UI);
  }

  /** Back to the default view (rotation, zoom, pan, plane; colour, clip, time and mode kept). */
  public void resetView() {
    synchronized (this) {
      ViewParams d = ViewParams.defaults(centre);
      view =
          d.withBgColor(view.bgColor())
              .withClipMode(view.clipMode())
              .withSampleRate(view.sampleRate())
              .withTime(view.time())
              .withRenderMode(view.renderMode());
    }
    fire(Change.VIEW);
  }

  /** Applies a (partial) viewParams JSON object atomically. */
  public void postView(JsonNode json) {
    ViewParams next;
    synchronized (this) {
      next = ParamsJson.mergeView(view, json);
      next.validate(frames);
      view = next;
    }
    fire(Change.VIEW);
  }

  /** Applies a (partial) renderParams JSON list or object atomically. */
  public void postRender(JsonNode json) {
    synchronized (this) {
      List<ChannelParams> next = ParamsJson.mergeRender(render, json);
      for (int i = 0; i < next.size(); i++) {
        next.get(i).validate(i);
      }
      render = List.copyOf(next);
    }
    fire(Change.RENDER);
  }

  /** Applies a (partial) uiParams JSON object atomically. */
  public void postUi(JsonNode json) {
    synchronized (this) {
      ui = ParamsJson.mergeUi(ui, json);
    }
    fire(Change.UI);
  }

  private void fire(Change c) {
    for (Listener l : listeners) {
      l.parametersChanged(c);
    }
  }
}
