package org.leversc.fiji.ui;

import java.awt.Color;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.function.UnaryOperator;
import javax.swing.JTextField;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureModel;

/**
 * One channel's opacity and dark, medium and bright levels as editable numbers, beside the sliders.
 * A number is applied on Enter or when the field loses focus; one that is not a number in range is
 * refused (the field turns red and says why) and nothing changes.
 *
 * <p>Numbers are shown through a {@link Units}: normalized values (SPEC §2) by default; raw units
 * of the image plug in there.
 */
final class LevelFields {

  /** How a level is shown: normalized [0, 1] to the displayed number and back. */
  interface Units {
    /** The displayed number of a normalized level. */
    double toShown(double normalized);

    /** The normalized level of a displayed number. */
    double fromShown(double shown);

    /** The shown range, as words for errors and tooltips. */
    String range();

    /** Normalized values, as the parameters hold them. */
    Units NORMALIZED =
        new Units() {
          public double toShown(double v) {
            return v;
          }

          public double fromShown(double v) {
            return v;
          }

          public String range() {
            return "0…1 (normalized)";
          }
        };
  }

  static final String OPACITY = "opacity";
  static final String DARK = "dark";
  static final String MEDIUM = "medium";
  static final String BRIGHT = "bright";

  private static final Color ERROR = new Color(255, 200, 200);

  private final FigureModel model;
  private final int index;
  private Units units = Units.NORMALIZED;
  private final Map<String, JTextField> fields = new LinkedHashMap<>();
  private final Color normal;
  private ChannelParams shown;

  LevelFields(FigureModel model, int index) {
    this.model = model;
    this.index = index;
    for (String level : new String[] {OPACITY, DARK, MEDIUM, BRIGHT}) {
      JTextField f = new JTextField(5);
      f.setName(level + index);
      f.setHorizontalAlignment(JTextField.RIGHT);
      f.addActionListener(e -> commit(level));
      f.addFocusListener(
          new FocusAdapter() {
            @Override
            public void focusLost(FocusEvent e) {
              commit(level);
            }
          });
      fields.put(level, f);
    }
    normal = fields.get(DARK).getBackground();
    setTips();
  }

  /** The field of a level ({@link #OPACITY}, {@link #DARK}, …), or null for other names. */
  JTextField field(String level) {
    return fields.get(level);
  }

  private void setTips() {
    String r = units.range();
    fields.get(OPACITY).setToolTipText("channel opacity: 0 transparent … 1 opaque");
    fields.get(DARK).setToolTipText("values at or below dark are not drawn (" + r + ")");
    fields
        .get(BRIGHT)
        .setToolTipText("values at or above bright are drawn at full intensity (" + r + ")");
    fields
        .get(MEDIUM)
        .setToolTipText(
            "intensity half-way between dark and bright: below 0.5 darkens, above brightens (0…1)");
  }

  /** Shows the model's values (not while the user is typing in a field). */
  void refresh(ChannelParams p) {
    shown = p;
    set(OPACITY, p.alpha());
    set(MEDIUM, p.medium());
    set(DARK, units.toShown(p.dark()));
    set(BRIGHT, units.toShown(p.bright()));
  }

  private void set(String level, double value) {
    JTextField f = fields.get(level);
    if (!f.isFocusOwner()) {
      f.setText(format(value));
      f.setBackground(normal);
    }
  }

  static String format(double v) {
    String s = String.format(Locale.ROOT, "%.4g", v);
    if (s.contains(".") && !s.contains("e")) {
      s = s.replaceAll("0+$", "").replaceAll("\\.$", "");
    }
    return s;
  }

  /** Applies a field's number, or refuses it with a reason. */
  void commit(String level) {
    JTextField f = fields.get(level);
    String text = f.getText().strip();
    double v;
    try {
      v = Double.parseDouble(text.replace(',', '.'));
    } catch (NumberFormatException e) {
      refuse(f, level + ": \"" + text + "\" is not a number");
      return;
    }
    boolean scaled = level.equals(DARK) || level.equals(BRIGHT);
    double n = scaled ? units.fromShown(v) : v;
    if (!(n >= 0 && n <= 1)) {
      refuse(f, level + " must be in " + (scaled ? units.range() : "0…1") + ", got " + text);
      return;
    }
    f.setBackground(normal);
    setTips();
    switch (level) {
      case OPACITY -> edit(p -> p.withAlpha(n));
      case MEDIUM -> edit(p -> p.withLevels(p.dark(), n, p.bright()));
      case DARK -> edit(p -> p.withLevels(n, p.medium(), Math.max(n, p.bright())));
      default -> edit(p -> p.withLevels(Math.min(n, p.dark()), p.medium(), n));
    }
  }

  private static void refuse(JTextField f, String why) {
    f.setBackground(ERROR);
    f.setToolTipText(why);
  }

  private void edit(UnaryOperator<ChannelParams> change) {
    model.update(
        s -> index < s.channels() ? s.withChannel(index, change.apply(s.render().get(index))) : s);
  }
}
