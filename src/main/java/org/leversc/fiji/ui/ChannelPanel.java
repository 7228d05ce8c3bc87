package org.leversc.fiji.ui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.function.UnaryOperator;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JColorChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.volume.ChannelInfo;

/**
 * One channel's controls: visibility, colour, opacity and the dark, medium and bright levels, with
 * a plot of the transfer function. Edits go to the parameter model; {@link #refresh(ChannelParams)}
 * shows what the model holds.
 */
final class ChannelPanel extends JPanel {

  private static final long serialVersionUID = 1L;
  static final int STEPS = 1000;

  private final transient FigureModel model;
  private final int index;
  final JCheckBox visible;
  final JButton color = new JButton();
  final JSlider alpha = slider();
  final JSlider dark = slider();
  final JSlider medium = slider();
  final JSlider bright = slider();
  final TransferPlot plot = new TransferPlot();
  final javax.swing.JComboBox<ColorMap> lut = new javax.swing.JComboBox<>();
  final javax.swing.JSpinner gamma =
      new javax.swing.JSpinner(new javax.swing.SpinnerNumberModel(1.0, 0.05, 10.0, 0.05));
  final JCheckBox labels = new JCheckBox("labels");
  final JLabel pickedId = new JLabel("id –");
  final JButton hideId = new JButton("Hide");
  final JButton onlyId = new JButton("Only");
  final JButton allIds = new JButton("All");
  private final JPanel mapRow = new JPanel(new java.awt.BorderLayout(4, 0));
  private final JPanel labelRow =
      new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.LEFT, 2, 0));
  private Long picked;
  final JLabel darkRaw = new JLabel(" ");
  final JLabel brightRaw = new JLabel(" ");
  final JButton auto = new JButton("Auto");
  final JLabel note = new JLabel();
  private transient ChannelInfo info;
  private transient java.util.function.Supplier<double[]> autoLevels;
  final LevelFields levels;
  private boolean updating;

  ChannelPanel(FigureModel model, int index, String name) {
    super(new GridBagLayout());
    this.model = model;
    this.index = index;
    levels = new LevelFields(model, index);
    setBorder(BorderFactory.createEmptyBorder(4, 4, 8, 4));
    visible = new JCheckBox(name, true);
    visible.setToolTipText(name);
    visible.setMinimumSize(new Dimension(40, visible.getPreferredSize().height)); // long names
    visible.setName("visible" + index);
    color.setName("color" + index);
    alpha.setName("alpha" + index);
    dark.setName("dark" + index);
    medium.setName("medium" + index);
    bright.setName("bright" + index);
    color.setPreferredSize(new Dimension(22, 22));
    color.setToolTipText("channel colour");
    GridBagConstraints c = new GridBagConstraints();
    c.insets = new Insets(1, 2, 1, 2);
    c.fill = GridBagConstraints.HORIZONTAL;
    c.gridx = 0;
    c.gridy = 0;
    c.gridwidth = 1;
    c.weightx = 1;
    add(visible, c);
    c.gridx = 1;
    c.weightx = 0;
    add(color, c);
    row(c, 1, "opacity", alpha, null);
    row(c, 2, "dark", dark, darkRaw);
    row(c, 3, "medium", medium, null);
    row(c, 4, "bright", bright, brightRaw);
    c.gridx = 0;
    c.gridy = 5;
    c.gridwidth = 2;
    add(plot, c);
    c.gridy = 6;
    JPanel autoRow = new JPanel(new java.awt.BorderLayout(4, 0));
    auto.setName("auto" + index);
    auto.setToolTipText(
        "dark at the background, bright near the top of the histogram, and an opacity at which"
            + " most rays do not saturate (the first look)");
    auto.setEnabled(false);
    note.setName("note" + index);
    autoRow.add(auto, java.awt.BorderLayout.WEST);
    autoRow.add(note, java.awt.BorderLayout.CENTER);
    add(autoRow, c);
    c.gridy = 7;
    buildMapRow();
    add(mapRow, c);
    c.gridy = 8;
    buildLabelRow();
    add(labelRow, c);
    plot.setName("plot" + index);
    plot.onDrag(
        (level, v) -> {
          switch (level) {
            case "dark" -> editLevels(v, null);
            case "bright" -> editLevels(null, v);
            default -> edit(p -> p.withLevels(p.dark(), v, p.bright()));
          }
        });
    auto.addActionListener(
        e -> {
          if (autoLevels != null) {
            double[] l = autoLevels.get();
            edit(
                p -> {
                  ChannelParams q = p.withLevels(l[0], p.medium(), Math.max(l[0], l[1]));
                  return l.length > 2 ? q.withAlpha(l[2]) : q;
                });
          }
        });

    visible.addActionListener(
        e -> {
          boolean shown = visible.isSelected();
          edit(p -> p.withVisible(shown));
        });
    alpha.addChangeListener(
        e -> {
          double a = value(alpha);
          edit(p -> p.withAlpha(a));
        });
    dark.addChangeListener(e -> editLevels(value(dark), null));
    bright.addChangeListener(e -> editLevels(null, value(bright)));
    medium.addChangeListener(
        e -> {
          double m = value(medium);
          edit(p -> p.withLevels(p.dark(), m, p.bright()));
        });
    color.addActionListener(
        e -> {
          double[] rgb = current().color();
          Color chosen =
              JColorChooser.showDialog(
                  this,
                  "Colour of " + name,
                  new Color((float) rgb[0], (float) rgb[1], (float) rgb[2]));
          if (chosen != null) {
            double[] rgbChosen =
                new double[] {
                  chosen.getRed() / 255.0, chosen.getGreen() / 255.0, chosen.getBlue() / 255.0
                };
            edit(p -> p.withColor(rgbChosen));
          }
        });
  }

  /** The colour map chooser (each entry with a strip of its colours) and the gamma. */
  private void buildMapRow() {
    lut.setName("lut" + index);
    gamma.setName("gamma" + index);
    labels.setName("labels" + index);
    lut.setToolTipText("colour map");
    gamma.setToolTipText("gamma: the intensity is raised to this power");
    labels.setToolTipText("the values are label ids, drawn as surfaces");
    for (String n : ColorMap.names()) {
      lut.addItem(ColorMap.named(n));
    }
    lut.setRenderer(new MapCell());
    mapRow.add(lut, java.awt.BorderLayout.CENTER);
    JPanel east = new JPanel(new java.awt.BorderLayout(2, 0));
    east.add(new JLabel("γ"), java.awt.BorderLayout.WEST);
    gamma.setPreferredSize(new Dimension(58, gamma.getPreferredSize().height));
    east.add(gamma, java.awt.BorderLayout.CENTER);
    east.add(labels, java.awt.BorderLayout.EAST);
    mapRow.add(east, java.awt.BorderLayout.EAST);
    lut.addActionListener(
        e -> {
          if (lut.getSelectedItem() instanceof ColorMap m) {
            edit(p -> p.withLut(m));
          }
        });
    gamma.addChangeListener(
        e -> {
          double g = ((Number) gamma.getValue()).doubleValue();
          edit(p -> p.withGamma(g));
        });
    labels.addActionListener(
        e -> {
          boolean on = labels.isSelected();
          edit(p -> p.withLabels(on));
        });
  }

  /** A label channel's picked id, and hiding it, showing only it, or every id again. */
  private void buildLabelRow() {
    pickedId.setName("pickedId" + index);
    hideId.setName("hideId" + index);
    onlyId.setName("onlyId" + index);
    allIds.setName("allIds" + index);
    hideId.setToolTipText("hide the id last clicked in the view");
    onlyId.setToolTipText("show only the id last clicked in the view");
    allIds.setToolTipText("show every id");
    labelRow.add(pickedId);
    labelRow.add(hideId);
    labelRow.add(onlyId);
    labelRow.add(allIds);
    hideId.addActionListener(
        e -> {
          if (picked != null) {
            int id = (int) (long) picked;
            edit(
                p -> {
                  int[] h = java.util.Arrays.copyOf(p.hiddenLabels(), p.hiddenLabels().length + 1);
                  h[h.length - 1] = id;
                  return p.withHiddenLabels(h);
                });
          }
        });
    onlyId.addActionListener(
        e -> {
          if (picked != null) {
            int id = (int) (long) picked;
            edit(p -> p.withSoloLabel(id));
          }
        });
    allIds.addActionListener(e -> edit(p -> p.withHiddenLabels(null).withSoloLabel(null)));
  }

  /** The id a click in the view picked on this (label) channel. */
  void picked(double raw) {
    if (Double.isNaN(raw) || raw == 0) {
      return;
    }
    picked = Math.round(raw);
    pickedId.setText("id " + picked);
    hideId.setEnabled(true);
    onlyId.setEnabled(true);
  }

  /** A list entry: the map's name beside a strip of its colours (solid: the channel's ramp). */
  private final class MapCell extends javax.swing.DefaultListCellRenderer {
    private static final long serialVersionUID = 1L;
    private transient ColorMap map;

    @Override
    public java.awt.Component getListCellRendererComponent(
        javax.swing.JList<?> list, Object value, int i, boolean selected, boolean focus) {
      super.getListCellRendererComponent(list, value, i, selected, focus);
      map = value instanceof ColorMap m ? m : null;
      setText(map == null ? "" : map.name());
      setBorder(BorderFactory.createEmptyBorder(1, 56, 1, 2));
      return this;
    }

    @Override
    protected void paintComponent(Graphics g) {
      super.paintComponent(g);
      if (map == null) {
        return;
      }
      double[] solid = current().color();
      int h = getHeight();
      for (int x = 0; x < 50; x++) {
        double v = x / 49.0;
        double[] c = map.color(v, solid);
        double k = map.isSolid() ? v : 1;
        g.setColor(new Color((float) (c[0] * k), (float) (c[1] * k), (float) (c[2] * k)));
        g.drawLine(2 + x, 2, 2 + x, h - 3);
      }
    }
  }

  /**
   * The channel's histogram behind its transfer function: counts of its stored values at time t
   * over [0, 1] (every voxel where there are at most a million, else a lattice spread over the
   * whole volume).
   */
  void histogram(org.leversc.fiji.volume.Volume v, int t) {
    ChannelInfo ci = v.channelInfo().get(index);
    long[] counts = new long[128];
    long voxels = v.voxelsPerChannel();
    int stride = (int) Math.max(1, voxels / 1_000_000);
    for (long i = 0; i < voxels; i += stride) {
      double value = Math.min(1, v.raw(t, index, (int) i) / (double) ci.full());
      counts[Math.min(counts.length - 1, (int) (value * counts.length))]++;
    }
    histogramCounts = counts;
    plot.histogram(counts, ReadoutFormat.raw(ci.min()), ReadoutFormat.raw(ci.max()));
  }

  private long[] histogramCounts = new long[0];

  /** The histogram shown (tests). */
  long[] histogramCounts() {
    return histogramCounts.clone();
  }

  /**
   * Tells the panel what its channel's values are: dark and bright are then shown in raw units
   * beside their sliders, a constant channel says so, and Auto sets the levels from {@code
   * autoLevels} (normalized [dark, bright], and an opacity where a third value is given).
   */
  void describe(ChannelInfo channel, java.util.function.Supplier<double[]> autoLevels) {
    this.info = channel;
    this.autoLevels = autoLevels;
    auto.setEnabled(autoLevels != null && !channel.constant());
    note.setText(
        channel.constant() ? "constant: " + ReadoutFormat.raw(channel.min()) + " everywhere" : "");
    refresh(current());
  }

  private String rawLevel(double level) {
    return info == null ? " " : ReadoutFormat.raw(info.min() + level * (info.max() - info.min()));
  }

  private void row(GridBagConstraints c, int y, String label, JSlider s, JLabel after) {
    c.gridy = y;
    c.gridx = 0;
    c.gridwidth = 1;
    c.weightx = 1;
    JPanel p = new JPanel(new java.awt.BorderLayout(4, 0));
    JLabel l = new JLabel(label);
    l.setPreferredSize(new Dimension(56, 16));
    p.add(l, java.awt.BorderLayout.WEST);
    p.add(s, java.awt.BorderLayout.CENTER);
    JPanel east = new JPanel(new java.awt.BorderLayout(2, 0));
    east.add(levels.field(label), java.awt.BorderLayout.WEST); // the level as a number
    if (after != null) { // and, for dark and bright, in the image's own units
      after.setName(s.getName() + "Raw");
      after.setPreferredSize(new Dimension(52, 16));
      east.add(after, java.awt.BorderLayout.EAST);
    }
    p.add(east, java.awt.BorderLayout.EAST);
    c.gridwidth = 2;
    add(p, c);
    c.gridwidth = 1;
  }

  private static JSlider slider() {
    JSlider s = new JSlider(0, STEPS, 0);
    s.setPreferredSize(new Dimension(120, 20));
    return s;
  }

  private static double value(JSlider s) {
    return s.getValue() / (double) STEPS;
  }

  private ChannelParams current() {
    return model.state().render().get(index);
  }

  /** Dark and bright stay ordered: moving one past the other pushes the other along. */
  private void editLevels(Double newDark, Double newBright) {
    edit(
        p -> {
          double d = newDark != null ? newDark : p.dark();
          double b = newBright != null ? newBright : p.bright();
          if (d > b) {
            if (newDark != null) {
              b = d;
            } else {
              d = b;
            }
          }
          return p.withLevels(d, p.medium(), b);
        });
  }

  /** Applies an edit of this channel to the model, atomically with every other change. */
  private void edit(UnaryOperator<ChannelParams> change) {
    if (!updating) {
      model.update(
          s ->
              index < s.channels() ? s.withChannel(index, change.apply(s.render().get(index))) : s);
    }
  }

  /** Selects the map, adding a custom one (an ImageJ LUT) to the list where it is not there. */
  private void selectMap(ColorMap m) {
    for (int i = 0; i < lut.getItemCount(); i++) {
      if (lut.getItemAt(i).equals(m)) {
        lut.setSelectedIndex(i);
        return;
      }
    }
    lut.addItem(m);
    lut.setSelectedItem(m);
  }

  /** Shows the model's values without echoing them back as edits. */
  void refresh(ChannelParams p) {
    updating = true;
    try {
      visible.setSelected(p.visible());
      double[] rgb = p.color();
      color.setBackground(new Color((float) rgb[0], (float) rgb[1], (float) rgb[2]));
      alpha.setValue((int) Math.round(p.alpha() * STEPS));
      dark.setValue((int) Math.round(p.dark() * STEPS));
      medium.setValue((int) Math.round(p.medium() * STEPS));
      bright.setValue((int) Math.round(p.bright() * STEPS));
      darkRaw.setText(rawLevel(p.dark()));
      brightRaw.setText(rawLevel(p.bright()));
      plot.show(p);
      levels.refresh(p);
      selectMap(p.lut());
      gamma.setValue(p.gamma());
      labels.setSelected(p.labels());
      labelRow.setVisible(p.labels());
      lut.setEnabled(!p.labels());
      gamma.setEnabled(!p.labels());
      hideId.setEnabled(picked != null);
      onlyId.setEnabled(picked != null);
      allIds.setEnabled(p.hiddenLabels().length > 0 || p.soloLabel() != null);
    } finally {
      updating = false;
    }
  }
}
