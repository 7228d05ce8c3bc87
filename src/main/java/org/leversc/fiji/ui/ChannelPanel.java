package org.leversc.fiji.ui;

import java.awt.Color;
import java.awt.Dimension;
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
  private final TransferPlot plot = new TransferPlot();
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
    } finally {
      updating = false;
    }
  }
}
