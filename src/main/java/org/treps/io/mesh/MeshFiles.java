package org.treps.io.mesh;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.treps.io.AtomicFiles;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.mesh.CanvasMesh;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;

/** Mesh exports for printers (STL), DCC tools (OBJ with its material and textures) and engines (GLB), chosen by the file name. */
public final class MeshFiles {
    public enum Format {
        STL, OBJ, GLB;

        /** By extension; a name with another one is bad input naming the three. */
        public static Format of(Path file) {
            String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
            for (Format f : values()) if (name.endsWith("." + f.name().toLowerCase(Locale.ROOT))) return f;
            throw new BadInputException(file, "unknown mesh format; name the file .stl, .obj or .glb");
        }
    }

    private MeshFiles() {}

    /** Every file an export to {@code target} writes: the file itself, and for OBJ its .mtl and two PNGs beside it. */
    public static List<Path> outputs(Path target) {
        if (Format.of(target) != Format.OBJ) return List.of(target);
        String name = baseName(target);
        return List.of(target, target.resolveSibling(name + ".mtl"), target.resolveSibling(name + "_colour.png"),
                target.resolveSibling(name + "_normal.png"));
    }

    /**
     * Writes {@code mesh} to {@code target} (and, for OBJ, the files beside it), each atomically. Refuses
     * before writing anything when any of them would replace one of {@code inputs}, and STL without a base
     * (a printer needs a closed solid).
     *
     * @param colour the colour image, unused (and may be null) for STL; likewise {@code normals}
     * @param objNormalY the OBJ's normal map convention; GLB's is always green up, as glTF requires
     * @return the files written
     */
    public static List<Path> write(CanvasMesh mesh, RgbaImage colour, NormalMap normals, YAxis objNormalY, Path target, Path... inputs) {
        return write(mesh, colour, normals, null, objNormalY, target, inputs);
    }

    /**
     * As {@link #write(CanvasMesh, RgbaImage, NormalMap, YAxis, Path, Path...)}, the GLB's material with {@code material}'s
     * occlusion, roughness and coat (null: a fixed roughness, no coat; STL and OBJ do not use it).
     */
    public static List<Path> write(CanvasMesh mesh, RgbaImage colour, NormalMap normals, MeshMaterial material, YAxis objNormalY, Path target,
                                   Path... inputs) {
        Format format = Format.of(target);
        List<Path> outputs = outputs(target);
        InputFiles in = InputFiles.of(inputs);
        for (Path p : outputs) in.refuse(p);
        String name = baseName(target);
        switch (format) {
            case STL -> {
                if (mesh.walls() == null) throw new BadInputException(target, "an STL for printing needs a base; give a base above 0 mm");
                AtomicFiles.write(target, temp -> StlFile.write(mesh, name, temp), inputs);
            }
            case OBJ -> {
                Path colourFile = outputs.get(2), normalFile = outputs.get(3);
                ImageFiles.writePng(colour, colourFile, inputs);
                NormalMapFiles.write(normals, normalFile, objNormalY, inputs);
                AtomicFiles.write(outputs.get(1), temp -> ObjFiles.writeMtl(name, colourFile.getFileName().toString(),
                        normalFile.getFileName().toString(), temp), inputs);
                AtomicFiles.write(target, temp -> ObjFiles.writeObj(mesh, name, temp), inputs);
            }
            case GLB -> {
                byte[] colourPng = png(ImageFiles.toBuffered(colour), target);
                byte[] normalPng = png(NormalMapFiles.toImage(normals, YAxis.UP, 8), target);
                byte[] ormPng = material == null ? null : orm(material, target);
                AtomicFiles.write(target, temp -> GlbFile.write(mesh, name, colourPng, normalPng, material, ormPng, temp), inputs);
            }
        }
        return outputs;
    }

    /**
     * Writes {@code mesh} to {@code target} in a format without textures (STL), as {@link #write} would, with
     * no colour or normal map computed for it; refuses a format that carries textures.
     */
    public static List<Path> writeGeometry(CanvasMesh mesh, Path target, Path... inputs) {
        if (Format.of(target) != Format.STL) throw new IllegalArgumentException(target + ": OBJ and GLB carry textures; use write");
        return write(mesh, null, null, YAxis.UP, target, inputs);
    }

    private static byte[] orm(MeshMaterial m, Path target) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            org.treps.io.PngEncoder.write(new org.treps.io.PngEncoder.Pixels(m.occlusion().width(), m.occlusion().height(), 3, 1,
                    m.occlusionRoughnessMetallic()), java.util.Map.of(), out);
        } catch (IOException e) {
            throw new BadInputException(target, "cannot encode a texture (" + e.getMessage() + ")", e);
        }
        return out.toByteArray();
    }

    private static byte[] png(java.awt.image.BufferedImage image, Path target) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            if (!ImageIO.write(image, "png", out)) throw new IOException("no PNG writer for this image type");
        } catch (IOException e) {
            throw new BadInputException(target, "cannot encode a texture (" + e.getMessage() + ")", e);
        }
        return out.toByteArray();
    }

    static String baseName(Path file) {
        String name = file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }
}
