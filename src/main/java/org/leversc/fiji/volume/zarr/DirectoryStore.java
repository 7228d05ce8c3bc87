package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/** A Zarr hierarchy in a local directory: a key is a file below it. */
public final class DirectoryStore implements ZarrStore {

  private final Path root;

  /**
   * @param root the directory holding the hierarchy's root metadata
   * @throws IOException when it is not a directory
   */
  public DirectoryStore(Path root) throws IOException {
    if (!Files.isDirectory(root)) {
      throw new IOException("not a directory: " + root);
    }
    this.root = root;
  }

  /** The directory this store reads. */
  public Path root() {
    return root;
  }

  @Override
  public byte[] get(String key) throws IOException {
    Path file = resolve(key);
    try {
      return Files.readAllBytes(file);
    } catch (NoSuchFileException e) {
      return null;
    } catch (IOException e) {
      if (Files.isDirectory(file)) {
        return null;
      }
      throw new IOException("cannot read " + file + ": " + e.getMessage(), e);
    }
  }

  @Override
  public String describe(String key) {
    return resolve(key).toString();
  }

  private Path resolve(String key) {
    if (key.startsWith("/") || key.contains("..") || key.contains("\\")) {
      throw new IllegalArgumentException("not a store key: " + key);
    }
    return key.isEmpty() ? root : root.resolve(key);
  }
}
