package org.leversc.fiji.params;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.type.TypeReference;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.leversc.fiji.math.ColorMap;

/**
 * The JSON wire form of the parameters (SPEC §5), as pure functions: reading a parameter set of a
 * {@link FigureState}, and merging a possibly partial object into one, which gives a new state
 * (fields not named keep their values, unknown fields are ignored, and a value of the wrong type or
 * shape is an {@link InvalidParameterException} naming it). Parsing is strict: one JSON value, no
 * trailing content.
 */
public final class ParamsJson {

  /** Configured once here and never handed out: Jackson mappers are thread-safe once configured. */
  private static final ObjectMapper MAPPER =
      new ObjectMapper().enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);

  /** The wire names of the three parameter sets, as in the API paths and snapshots. */
  public static final List<String> KINDS = List.of("viewParams", "renderParams", "uiParams");

  /** The wire form of {@code viewParams.level} {@link ViewParams#LEVEL_AUTO}. */
  public static final String LEVEL_AUTO = "auto";

  private ParamsJson() {}

  /** One parameter set of a state by its wire name. */
  public static JsonNode read(FigureState state, String kind) {
    return switch (kind) {
      case "viewParams" -> toJson(state.view());
      case "renderParams" -> toJson(state.render());
      case "uiParams" -> toJson(state.ui());
      default -> throw unknownKind(kind);
    };
  }

  /**
   * {@code state} with a (partial) update of one parameter set applied, validated whole.
   *
   * @throws InvalidParameterException naming the first bad field
   */
  public static FigureState merge(FigureState state, String kind, JsonNode value) {
    return switch (kind) {
      case "viewParams" -> {
        ViewParams v = mergeView(state.view(), value);
        ImageLevels.requireValid(v, state);
        yield state.withView(v);
      }
      case "renderParams" -> state.withRender(mergeRender(state.render(), value));
      case "uiParams" -> state.withUi(mergeUi(state.ui(), value));
      default -> throw unknownKind(kind);
    };
  }

  /** Field names a channel object may carry besides those {@link #read} writes. */
  private static final List<String> CHANNEL_ALIASES = List.of("color");

  /**
   * The fields of an update that {@link #merge} ignores (SPEC §5: unknown fields are accepted, as
   * clients send back what they read, and named so a typo shows), as paths such as {@code
   * viewParams.zom} or {@code renderParams[1].colour}, in the order sent. A field is known where
   * {@link #read} writes it (so a new parameter is known once it is on the wire), or is an alias.
   * Empty where {@code value} is not of the set's shape, or names channels the state does not have
   * (merge refuses both).
   */
  public static List<String> ignoredFields(FigureState state, String kind, JsonNode value) {
    List<String> ignored = new ArrayList<>();
    JsonNode known = read(state, kind);
    if (kind.equals("renderParams")) {
      java.util.Set<String> names = new java.util.HashSet<>(CHANNEL_ALIASES);
      if (known.size() == 0) {
        return ignored; // no channels: merge refuses any update
      }
      known.get(0).fieldNames().forEachRemaining(names::add);
      if (value != null && value.isObject()) {
        unknown(value, names, kind + "[0].", ignored);
      } else if (value != null && value.isArray()) {
        for (int i = 0; i < value.size(); i++) {
          unknown(value.get(i), names, kind + "[" + i + "].", ignored);
        }
      }
    } else {
      java.util.Set<String> names = new java.util.HashSet<>();
      known.fieldNames().forEachRemaining(names::add);
      unknown(value, names, kind + ".", ignored);
    }
    return ignored;
  }

  private static void unknown(
      JsonNode object, java.util.Set<String> known, String prefix, List<String> into) {
    if (object != null && object.isObject()) {
      object
          .fieldNames()
          .forEachRemaining(
              f -> {
                if (!known.contains(f)) {
                  into.add(prefix + f);
                }
              });
    }
  }

  private static IllegalArgumentException unknownKind(String kind) {
    return new IllegalArgumentException(
        "parameters are viewParams, renderParams or uiParams, not \"" + kind + "\"");
  }

  /** All three sets as one object {viewParams, renderParams, uiParams}. */
  public static ObjectNode snapshot(FigureState s) {
    ObjectNode o = object();
    o.set("viewParams", toJson(s.view()));
    o.set("renderParams", toJson(s.render()));
    o.set("uiParams", toJson(s.ui()));
    return o;
  }

  /** {@code state} with a {@link #snapshot} applied (sets it does not name are left alone). */
  public static FigureState restore(FigureState state, JsonNode snapshot) {
    if (snapshot == null || !snapshot.isObject()) {
      throw new InvalidParameterException("snapshot", "must be a JSON object");
    }
    FigureState s = state;
    for (String kind : KINDS) {
      if (snapshot.has(kind)) {
        s = merge(s, kind, snapshot.get(kind));
      }
    }
    return s;
  }

  /**
   * Parses one JSON value.
   *
   * @throws IllegalArgumentException where the text is not exactly one JSON value
   */
  public static JsonNode parse(String text) {
    try {
      return MAPPER.readTree(text);
    } catch (JsonProcessingException e) {
      throw new IllegalArgumentException("not valid JSON: " + e.getOriginalMessage(), e);
    }
  }

  /** As {@link #parse(String)}, from UTF-8 bytes. */
  public static JsonNode parse(byte[] utf8) {
    try {
      return MAPPER.readTree(utf8);
    } catch (java.io.IOException e) {
      String m = e instanceof JsonProcessingException j ? j.getOriginalMessage() : e.getMessage();
      throw new IllegalArgumentException("not valid JSON: " + m, e);
    }
  }

  /** As {@link #parse(String)}, from a file. */
  public static JsonNode parse(java.nio.file.Path file) throws java.io.IOException {
    return parse(java.nio.file.Files.readAllBytes(file));
  }

  /** Maps, lists, strings, numbers and booleans (what scripts hold) as a JSON tree. */
  public static JsonNode tree(Object value) {
    if (value instanceof JsonNode n) {
      return n;
    }
    if (value instanceof String s) {
      return parse(s);
    }
    return MAPPER.valueToTree(value);
  }

  /** A JSON object as a plain map (nested maps and lists), for scripts. */
  public static Map<String, Object> toMap(JsonNode node) {
    return MAPPER.convertValue(node, new TypeReference<Map<String, Object>>() {});
  }

  /** A JSON array as a plain list (of maps, lists and values), for scripts. */
  public static List<Object> toList(JsonNode node) {
    return MAPPER.convertValue(node, new TypeReference<List<Object>>() {});
  }

  /** The compact UTF-8 form of a tree. */
  public static byte[] bytes(JsonNode node) {
    try {
      return MAPPER.writeValueAsBytes(node);
    } catch (JsonProcessingException e) {
      throw new IllegalStateException(e); // a tree always serializes
    }
  }

  /** A new, empty JSON object. */
  public static ObjectNode object() {
    return JsonNodeFactory.instance.objectNode();
  }

  public static ObjectNode toJson(ViewParams v) {
    ObjectNode o = object();
    o.set("worldRot", array(v.worldRot()));
    o.put("zoom", v.zoom());
    o.set("pan", array(v.pan()));
    o.set("bgColor", array(v.bgColor()));
    o.put("clipMode", v.clipMode().code());
    o.set("planeCenter", array(v.planeCenter()));
    o.put("sampleRate", v.sampleRate());
    o.put("time", v.time());
    o.put("renderMode", v.renderMode().wireName());
    if (v.autoLevel()) {
      o.put("level", LEVEL_AUTO);
    } else {
      o.put("level", v.level());
    }
    return o;
  }

  public static ArrayNode toJson(List<ChannelParams> channels) {
    ArrayNode a = JsonNodeFactory.instance.arrayNode();
    for (ChannelParams c : channels) {
      ObjectNode o = a.addObject();
      o.put("alpha", c.alpha());
      o.put("dark", c.dark());
      o.put("medium", c.medium());
      o.put("bright", c.bright());
      o.set("color_", array(c.color()));
      o.put("visible", c.visible());
      o.put("lut", c.lut().name());
      o.put("gamma", c.gamma());
      o.put("labels", c.labels());
      ArrayNode hidden = o.putArray("hiddenLabels");
      for (int id : c.hiddenLabels()) {
        hidden.add(id);
      }
      if (c.soloLabel() == null) {
        o.putNull("soloLabel");
      } else {
        o.put("soloLabel", c.soloLabel());
      }
    }
    return a;
  }

  public static ObjectNode toJson(UiParams ui) {
    ObjectNode o = object();
    for (Map.Entry<String, String> e : ui.asWireMap().entrySet()) {
      o.put(e.getKey(), e.getValue());
    }
    return o;
  }

  private static ArrayNode array(double[] values) {
    ArrayNode a = JsonNodeFactory.instance.arrayNode();
    for (double v : values) {
      a.add(v);
    }
    return a;
  }

  /** {@code current} with the fields {@code node} names replaced; not yet range-checked. */
  public static ViewParams mergeView(ViewParams current, JsonNode node) {
    String p = "viewParams";
    requireObject(p, node);
    ViewParams v = current;
    if (node.has("worldRot")) {
      v = v.withWorldRot(worldRot(p + ".worldRot", node.get("worldRot")));
    }
    if (node.has("zoom")) {
      v = v.withZoom(number(p + ".zoom", node.get("zoom")));
    }
    if (node.has("pan")) {
      double[] pan = numbers(p + ".pan", node.get("pan"), 2);
      v = v.withPan(pan[0], pan[1]);
    }
    if (node.has("bgColor")) {
      v = v.withBgColor(numbers(p + ".bgColor", node.get("bgColor"), 3));
    }
    if (node.has("clipMode")) {
      String field = p + ".clipMode";
      v = v.withClipMode(ClipMode.ofCode(field, integer(field, node.get("clipMode"))));
    }
    if (node.has("planeCenter")) {
      v = v.withPlaneCenter(numbers(p + ".planeCenter", node.get("planeCenter"), 3));
    }
    if (node.has("sampleRate")) {
      v = v.withSampleRate(number(p + ".sampleRate", node.get("sampleRate")));
    }
    if (node.has("time")) {
      v = v.withTime(integer(p + ".time", node.get("time")));
    }
    if (node.has("renderMode")) {
      JsonNode m = node.get("renderMode");
      String field = p + ".renderMode";
      if (!m.isTextual()) {
        throw new InvalidParameterException(field, "must be \"composite\" or \"mip\", got " + m);
      }
      v = v.withRenderMode(RenderMode.parse(field, m.asText()));
    }
    if (node.has("level")) {
      v = v.withLevel(level(p + ".level", node.get("level")));
    }
    return v;
  }

  /** {@code "auto"} or an integer ≥ 0 (SPEC §5); the upper bound is the image's (validate). */
  private static int level(String field, JsonNode n) {
    if (n.isTextual() && n.asText().equalsIgnoreCase(LEVEL_AUTO)) {
      return ViewParams.LEVEL_AUTO;
    }
    if (n.isNumber()) {
      double d = n.asDouble();
      if (d == Math.rint(d) && d >= 0 && d <= Integer.MAX_VALUE) {
        return (int) d;
      }
    }
    throw new InvalidParameterException(
        field, "must be \"auto\" or an integer ≥ 0 (a resolution level), got " + n);
  }

  /**
   * {@code current} with the channels {@code node} names updated: a list updates the first
   * channels, a single object (as MATLAB sends for one channel) means channel 1, and a list longer
   * than the channels is refused.
   */
  public static List<ChannelParams> mergeRender(List<ChannelParams> current, JsonNode node) {
    List<JsonNode> items = new ArrayList<>();
    if (node != null && node.isObject()) {
      items.add(node);
    } else if (node != null && node.isArray()) {
      node.forEach(items::add);
    } else {
      throw new InvalidParameterException(
          "renderParams", "must be a list of channel objects or one object");
    }
    if (items.size() > current.size()) {
      throw new InvalidParameterException(
          "renderParams",
          "has " + items.size() + " entries, the image has " + current.size() + " channels");
    }
    List<ChannelParams> out = new ArrayList<>(current);
    for (int i = 0; i < items.size(); i++) {
      out.set(i, mergeChannel(current.get(i), items.get(i), "renderParams[" + i + "]"));
    }
    return out;
  }

  private static ChannelParams mergeChannel(ChannelParams c, JsonNode n, String p) {
    requireObject(p, n);
    if (n.has("alpha")) {
      c = c.withAlpha(number(p + ".alpha", n.get("alpha")));
    }
    double dark = n.has("dark") ? number(p + ".dark", n.get("dark")) : c.dark();
    double medium = n.has("medium") ? number(p + ".medium", n.get("medium")) : c.medium();
    double bright = n.has("bright") ? number(p + ".bright", n.get("bright")) : c.bright();
    // A level moved past the other, which the request leaves as it was (absent, or sent back
    // unchanged, as MATLAB sends the whole set), pushes it along as the sliders do: a script
    // written for levels 0…1 may set dark above the first look's bright. Both moved and
    // crossed is still refused.
    boolean darkKept = !n.has("dark") || dark == c.dark();
    boolean brightKept = !n.has("bright") || bright == c.bright();
    if (dark > bright && brightKept && !darkKept) {
      bright = dark;
    } else if (dark > bright && darkKept && !brightKept) {
      dark = bright;
    }
    c = c.withLevels(dark, medium, bright);
    // color_ is the original name; color is accepted too, color_ winning where both are sent.
    if (n.has("color_")) {
      c = c.withColor(numbers(p + ".color_", n.get("color_"), 3));
    } else if (n.has("color")) {
      c = c.withColor(numbers(p + ".color", n.get("color"), 3));
    }
    if (n.has("visible")) {
      c = c.withVisible(bool(p + ".visible", n.get("visible")));
    }
    if (n.has("lut")) {
      c = c.withLut(colorMap(p + ".lut", n.get("lut"), c.lut()));
    }
    if (n.has("gamma")) {
      c = c.withGamma(number(p + ".gamma", n.get("gamma")));
    }
    if (n.has("labels")) {
      c = c.withLabels(bool(p + ".labels", n.get("labels")));
    }
    if (n.has("hiddenLabels")) {
      c = c.withHiddenLabels(ids(p + ".hiddenLabels", n.get("hiddenLabels")));
    }
    if (n.has("soloLabel")) {
      JsonNode solo = n.get("soloLabel");
      // MATLAB reads null as [] and writes [] back: both mean no solo id.
      boolean none = solo.isNull() || (solo.isArray() && solo.isEmpty());
      c = c.withSoloLabel(none ? null : integer(p + ".soloLabel", solo));
    }
    return c;
  }

  /**
   * A colour map by name; the current map's own name keeps it (a custom map, e.g. an ImageJ LUT,
   * reads back under its name and a client sends that back).
   */
  private static ColorMap colorMap(String field, JsonNode n, ColorMap current) {
    if (!n.isTextual()) {
      throw new InvalidParameterException(field, "must be the name of a colour map, got " + n);
    }
    if (n.asText().equals(current.name())) {
      return current;
    }
    try {
      return ColorMap.named(n.asText());
    } catch (IllegalArgumentException e) {
      throw new InvalidParameterException(field, e.getMessage());
    }
  }

  /** A list of integer ids (a single number is one id). */
  private static int[] ids(String field, JsonNode n) {
    if (n.isNumber()) {
      return new int[] {integer(field, n)};
    }
    if (!n.isArray()) {
      throw new InvalidParameterException(field, "must be a list of integer ids, got " + n);
    }
    int[] out = new int[n.size()];
    for (int i = 0; i < out.length; i++) {
      out[i] = integer(field + "[" + i + "]", n.get(i));
    }
    return out;
  }

  /** {@code current} with the elements {@code node} names set; values must be strings. */
  public static UiParams mergeUi(UiParams current, JsonNode node) {
    requireObject("uiParams", node);
    UiParams u = current;
    for (UiElement e : UiElement.values()) {
      String f = e.wireName();
      if (node.has(f)) {
        JsonNode v = node.get(f);
        if (v.isTextual()) {
          u = u.withWireValue(e, v.asText());
        } else if (v.isBoolean()) {
          u = u.withShown(e, v.asBoolean());
        } else {
          throw new InvalidParameterException(
              "uiParams." + f, "must be a string (\"none\" hides), got " + v);
        }
      }
    }
    return u;
  }

  private static void requireObject(String field, JsonNode n) {
    if (n == null || !n.isObject()) {
      throw new InvalidParameterException(field, "must be a JSON object");
    }
  }

  private static double number(String field, JsonNode n) {
    if (n == null || !n.isNumber()) {
      throw new InvalidParameterException(field, "must be a number, got " + n);
    }
    return n.asDouble();
  }

  private static int integer(String field, JsonNode n) {
    double d = number(field, n);
    if (d != Math.rint(d) || Math.abs(d) > Integer.MAX_VALUE) {
      throw new InvalidParameterException(field, "must be an integer, got " + n);
    }
    return (int) d;
  }

  private static boolean bool(String field, JsonNode n) {
    if (n.isBoolean()) {
      return n.asBoolean();
    }
    if (n.isNumber() && (n.asDouble() == 0 || n.asDouble() == 1)) {
      return n.asDouble() == 1; // MATLAB may send logicals as 0/1
    }
    throw new InvalidParameterException(field, "must be true or false, got " + n);
  }

  private static double[] numbers(String field, JsonNode n, int count) {
    if (n == null || !n.isArray()) {
      throw new InvalidParameterException(field, "must be a list of " + count + " numbers");
    }
    if (n.size() != count) {
      throw new InvalidParameterException(field, "needs " + count + " numbers, got " + n.size());
    }
    double[] out = new double[count];
    for (int i = 0; i < count; i++) {
      out[i] = number(field + "[" + i + "]", n.get(i));
    }
    return out;
  }

  /** 16 numbers column-major, or a 4×4 list of rows (MATLAB's jsonencode of a matrix). */
  private static double[] worldRot(String field, JsonNode n) {
    if (n != null && n.isArray() && n.size() == 4 && n.get(0).isArray()) {
      double[] out = new double[16];
      for (int r = 0; r < 4; r++) {
        double[] row = numbers(field + "[" + r + "]", n.get(r), 4);
        for (int c = 0; c < 4; c++) {
          out[c * 4 + r] = row[c];
        }
      }
      return out;
    }
    return numbers(field, n, 16);
  }
}
