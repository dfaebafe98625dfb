/*
 * DumpPrimitives: read the geometry of Java3D's utility primitives (Box, Cone,
 * Cylinder, Sphere) out of the real Java3D and print it as JSON.
 *
 * Used to produce tests/data/java3d_primitives/primitives.json; see README.md
 * in this folder for the exact commands.  Needs an X display (Java3D's
 * VirtualUniverse refuses to initialise headless): run it under xvfb-run.
 */

import com.sun.j3d.utils.geometry.Box;
import com.sun.j3d.utils.geometry.Cone;
import com.sun.j3d.utils.geometry.Cylinder;
import com.sun.j3d.utils.geometry.Primitive;
import com.sun.j3d.utils.geometry.Sphere;

import javax.media.j3d.Appearance;
import javax.media.j3d.BoundingBox;
import javax.media.j3d.BoundingSphere;
import javax.media.j3d.Bounds;
import javax.media.j3d.Geometry;
import javax.media.j3d.GeometryArray;
import javax.media.j3d.GeometryStripArray;
import javax.media.j3d.Material;
import javax.media.j3d.SceneGraphObject;
import javax.media.j3d.Shape3D;
import javax.media.j3d.VirtualUniverse;
import javax.vecmath.Color3f;
import javax.vecmath.Point3d;

import java.io.FileOutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

public class DumpPrimitives {

    static final int N = Primitive.GENERATE_NORMALS;
    static final int T = Primitive.GENERATE_TEXTURE_COORDS;
    static final int IN = Primitive.GENERATE_NORMALS_INWARD;
    static final int YUP = Primitive.GENERATE_TEXTURE_COORDS_Y_UP;
    static final int NOSHARE = Primitive.GEOMETRY_NOT_SHARED;
    static final int PICK = Primitive.ENABLE_GEOMETRY_PICKING;
    static final int MODIFY = Primitive.ENABLE_APPEARANCE_MODIFY;

    /** Builds one primitive (called twice per case: fresh, then from the cache). */
    interface Maker {
        Primitive make();
    }

    static final class Case {
        final String name, kind, ctor;
        final Object[] args;
        final Maker maker;

        Case(String name, String kind, String ctor, Object[] args, Maker maker) {
            this.name = name;
            this.kind = kind;
            this.ctor = ctor;
            this.args = args;
            this.maker = maker;
        }
    }

    static Object[] a(Object... xs) {
        return xs;
    }

    static List<Case> cases() {
        List<Case> c = new ArrayList<>();
        // ---- Box ---------------------------------------------------------------
        c.add(new Case("box_default", "Box", "()", a(), () -> new Box()));
        c.add(new Case("box_dims_ap", "Box", "(x,y,z,ap)", a(0.5f, 1.5f, 2.5f, null),
                () -> new Box(0.5f, 1.5f, 2.5f, null)));
        c.add(new Case("box_n_t", "Box", "(x,y,z,flags,ap)", a(0.5f, 1.5f, 2.5f, N | T, null),
                () -> new Box(0.5f, 1.5f, 2.5f, N | T, null)));
        c.add(new Case("box_coords_only", "Box", "(x,y,z,flags,ap)", a(0.3f, 0.2f, 0.1f, 0, null),
                () -> new Box(0.3f, 0.2f, 0.1f, 0, null)));
        c.add(new Case("box_inward_t", "Box", "(x,y,z,flags,ap)", a(1f, 1f, 1f, N | IN | T, null),
                () -> new Box(1f, 1f, 1f, N | IN | T, null)));
        c.add(new Case("box_t_yup", "Box", "(x,y,z,flags,ap)", a(1f, 2f, 3f, T | YUP, null),
                () -> new Box(1f, 2f, 3f, T | YUP, null)));
        c.add(new Case("box_yup_without_t", "Box", "(x,y,z,flags,ap)", a(1f, 1f, 1f, N | YUP, null),
                () -> new Box(1f, 1f, 1f, N | YUP, null)));
        c.add(new Case("box_two_tex_units", "Box", "(x,y,z,flags,ap,numTexUnit)", a(0.25f, 0.5f, 0.75f, N | T, null, 2),
                () -> new Box(0.25f, 0.5f, 0.75f, N | T, null, 2)));
        c.add(new Case("box_pick_modify", "Box", "(x,y,z,flags,ap)", a(1f, 1f, 1f, N | PICK | MODIFY, null),
                () -> new Box(1f, 1f, 1f, N | PICK | MODIFY, null)));
        // ---- Cone --------------------------------------------------------------
        c.add(new Case("cone_default", "Cone", "()", a(), () -> new Cone()));
        c.add(new Case("cone_rh", "Cone", "(r,h)", a(0.3f, 0.6f), () -> new Cone(0.3f, 0.6f)));
        c.add(new Case("cone_rh_ap", "Cone", "(r,h,ap)", a(0.5f, 1f, null), () -> new Cone(0.5f, 1f, null)));
        c.add(new Case("cone_scene", "Cone", "(r,h,flags,ap)", a(0.3f, 0.6f, N, null),
                () -> new Cone(0.3f, 0.6f, N, null)));
        c.add(new Case("cone_n_t", "Cone", "(r,h,flags,ap)", a(1f, 2f, N | T, null),
                () -> new Cone(1f, 2f, N | T, null)));
        c.add(new Case("cone_div_8x3", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(0.5f, 1.5f, N | T, 8, 3, null),
                () -> new Cone(0.5f, 1.5f, N | T, 8, 3, null)));
        c.add(new Case("cone_inward_10x2", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, N | IN | T, 10, 2, null),
                () -> new Cone(1f, 2f, N | IN | T, 10, 2, null)));
        c.add(new Case("cone_t_yup_6x2", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, T | YUP, 6, 2, null),
                () -> new Cone(1f, 2f, T | YUP, 6, 2, null)));
        c.add(new Case("cone_all_7x1", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(1.25f, 0.75f, N | IN | T | YUP, 7, 1, null),
                () -> new Cone(1.25f, 0.75f, N | IN | T | YUP, 7, 1, null)));
        c.add(new Case("cone_coords_5x4", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(2f, 1f, 0, 5, 4, null),
                () -> new Cone(2f, 1f, 0, 5, 4, null)));
        c.add(new Case("cone_pick_modify", "Cone", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, N | PICK | MODIFY, 4, 2, null),
                () -> new Cone(1f, 2f, N | PICK | MODIFY, 4, 2, null)));
        // ---- Cylinder ----------------------------------------------------------
        c.add(new Case("cyl_default", "Cylinder", "()", a(), () -> new Cylinder()));
        c.add(new Case("cyl_rh", "Cylinder", "(r,h)", a(0.5f, 3f), () -> new Cylinder(0.5f, 3f)));
        c.add(new Case("cyl_rh_ap", "Cylinder", "(r,h,ap)", a(0.3f, 0.7f, null), () -> new Cylinder(0.3f, 0.7f, null)));
        c.add(new Case("cyl_n_t", "Cylinder", "(r,h,flags,ap)", a(1f, 2f, N | T, null),
                () -> new Cylinder(1f, 2f, N | T, null)));
        c.add(new Case("cyl_div_12x3", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(0.5f, 3f, N | T, 12, 3, null),
                () -> new Cylinder(0.5f, 3f, N | T, 12, 3, null)));
        c.add(new Case("cyl_inward_8x2", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, N | IN | T, 8, 2, null),
                () -> new Cylinder(1f, 2f, N | IN | T, 8, 2, null)));
        c.add(new Case("cyl_t_yup_5x1", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, T | YUP, 5, 1, null),
                () -> new Cylinder(1f, 2f, T | YUP, 5, 1, null)));
        c.add(new Case("cyl_all_6x2", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(0.8f, 1.1f, N | IN | T | YUP, 6, 2, null),
                () -> new Cylinder(0.8f, 1.1f, N | IN | T | YUP, 6, 2, null)));
        c.add(new Case("cyl_coords_3x1", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(2f, 0.5f, 0, 3, 1, null),
                () -> new Cylinder(2f, 0.5f, 0, 3, 1, null)));
        c.add(new Case("cyl_pick_modify", "Cylinder", "(r,h,flags,xdiv,ydiv,ap)", a(1f, 2f, N | PICK | MODIFY, 4, 1, null),
                () -> new Cylinder(1f, 2f, N | PICK | MODIFY, 4, 1, null)));
        // ---- Sphere ------------------------------------------------------------
        c.add(new Case("sph_default", "Sphere", "()", a(), () -> new Sphere()));
        c.add(new Case("sph_r", "Sphere", "(r)", a(0.7f), () -> new Sphere(0.7f)));
        c.add(new Case("sph_r_ap", "Sphere", "(r,ap)", a(0.6f, null), () -> new Sphere(0.6f, null)));
        c.add(new Case("sph_scene_lit", "Sphere", "(r,flags,ap)", a(0.4f, N, null),
                () -> new Sphere(0.4f, N, null)));
        c.add(new Case("sph_scene_tex50", "Sphere", "(r,flags,div)", a(0.4f, T, 50),
                () -> new Sphere(0.4f, T, 50)));
        c.add(new Case("sph_n_t_10", "Sphere", "(r,flags,div)", a(1f, N | T, 10), () -> new Sphere(1f, N | T, 10)));
        c.add(new Case("sph_inward_8", "Sphere", "(r,flags,div,ap)", a(1.5f, N | IN | T, 8, null),
                () -> new Sphere(1.5f, N | IN | T, 8, null)));
        c.add(new Case("sph_t_yup_12", "Sphere", "(r,flags,div)", a(2f, T | YUP, 12), () -> new Sphere(2f, T | YUP, 12)));
        c.add(new Case("sph_div3", "Sphere", "(r,flags,div)", a(1f, N, 3), () -> new Sphere(1f, N, 3)));
        c.add(new Case("sph_all_6", "Sphere", "(r,flags,div)", a(1f, N | IN | T | YUP, 6),
                () -> new Sphere(1f, N | IN | T | YUP, 6)));
        c.add(new Case("sph_coords_4", "Sphere", "(r,flags,div)", a(0.5f, 0, 4), () -> new Sphere(0.5f, 0, 4)));
        c.add(new Case("sph_pick_modify", "Sphere", "(r,flags,div)", a(1f, N | PICK | MODIFY, 4),
                () -> new Sphere(1f, N | PICK | MODIFY, 4)));
        return c;
    }

    // ---- JSON helpers ----------------------------------------------------------
    static String f(float x) {
        if (Float.isNaN(x) || Float.isInfinite(x)) return "\"" + x + "\"";
        return Float.toString(x);
    }

    static String d(double x) {
        if (Double.isNaN(x) || Double.isInfinite(x)) return "\"" + x + "\"";
        return Double.toString(x);
    }

    static String floats(float[] xs) {
        if (xs == null) return "null";
        StringBuilder b = new StringBuilder("[");
        for (int i = 0; i < xs.length; i++) {
            if (i > 0) b.append(',');
            b.append(f(xs[i]));
        }
        return b.append(']').toString();
    }

    static String ints(int[] xs) {
        if (xs == null) return "null";
        StringBuilder b = new StringBuilder("[");
        for (int i = 0; i < xs.length; i++) {
            if (i > 0) b.append(',');
            b.append(xs[i]);
        }
        return b.append(']').toString();
    }

    static String str(String s) {
        return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
    }

    static String arg(Object o) {
        if (o == null) return "null";
        if (o instanceof Float) return f((Float) o);
        return o.toString();
    }

    static String caps(SceneGraphObject o) {
        StringBuilder b = new StringBuilder("[");
        boolean first = true;
        for (int bit = 0; bit < 64; bit++) {
            boolean set;
            try {
                set = o.getCapability(bit);
            } catch (RuntimeException e) {
                continue;
            }
            if (set) {
                if (!first) b.append(',');
                b.append(bit);
                first = false;
            }
        }
        return b.append(']').toString();
    }

    static String bounds(Bounds bo) {
        if (bo instanceof BoundingSphere) {
            BoundingSphere s = (BoundingSphere) bo;
            Point3d c = new Point3d();
            s.getCenter(c);
            return "{\"type\":\"BoundingSphere\",\"center\":[" + d(c.x) + "," + d(c.y) + "," + d(c.z)
                    + "],\"radius\":" + d(s.getRadius()) + "}";
        }
        if (bo instanceof BoundingBox) {
            BoundingBox bb = (BoundingBox) bo;
            Point3d lo = new Point3d(), hi = new Point3d();
            bb.getLower(lo);
            bb.getUpper(hi);
            return "{\"type\":\"BoundingBox\",\"lower\":[" + d(lo.x) + "," + d(lo.y) + "," + d(lo.z)
                    + "],\"upper\":[" + d(hi.x) + "," + d(hi.y) + "," + d(hi.z) + "]}";
        }
        return bo == null ? "null" : str(bo.toString());
    }

    static String color(Material m, int which) {
        Color3f c = new Color3f();
        switch (which) {
            case 0: m.getAmbientColor(c); break;
            case 1: m.getEmissiveColor(c); break;
            case 2: m.getDiffuseColor(c); break;
            default: m.getSpecularColor(c); break;
        }
        return "[" + f(c.x) + "," + f(c.y) + "," + f(c.z) + "]";
    }

    static String geometry(Geometry g) {
        StringBuilder b = new StringBuilder("{");
        b.append("\"class\":").append(str(g.getClass().getSimpleName()));
        b.append(",\"caps\":").append(caps(g));
        if (!(g instanceof GeometryArray)) return b.append('}').toString();
        GeometryArray ga = (GeometryArray) g;
        int n = ga.getVertexCount();
        int fmt = ga.getVertexFormat();
        b.append(",\"vertexFormat\":").append(fmt);
        b.append(",\"vertexCount\":").append(n);
        b.append(",\"validVertexCount\":").append(ga.getValidVertexCount());
        b.append(",\"texCoordSetCount\":").append(ga.getTexCoordSetCount());
        int[] map = new int[ga.getTexCoordSetMapLength()];
        ga.getTexCoordSetMap(map);
        b.append(",\"texCoordSetMap\":").append(ints(map));
        if (ga instanceof GeometryStripArray) {
            GeometryStripArray gs = (GeometryStripArray) ga;
            int[] counts = new int[gs.getNumStrips()];
            gs.getStripVertexCounts(counts);
            b.append(",\"stripVertexCounts\":").append(ints(counts));
        } else {
            b.append(",\"stripVertexCounts\":null");
        }
        float[] coords = new float[3 * n];
        ga.getCoordinates(0, coords);
        b.append(",\"coordinates\":").append(floats(coords));
        float[] normals = null;
        if ((fmt & GeometryArray.NORMALS) != 0) {
            normals = new float[3 * n];
            ga.getNormals(0, normals);
        }
        b.append(",\"normals\":").append(floats(normals));
        float[] tex = null;
        if ((fmt & GeometryArray.TEXTURE_COORDINATE_2) != 0) {
            tex = new float[2 * n];
            ga.getTextureCoordinates(0, 0, tex);
        }
        b.append(",\"textureCoordinates\":").append(floats(tex));
        return b.append('}').toString();
    }

    static int partCount(String kind) {
        switch (kind) {
            case "Box": return 6;
            case "Cone": return 2;
            case "Cylinder": return 3;
            default: return 1;
        }
    }

    static String dumpCase(Case cs) {
        Primitive.clearGeometryCache();
        Primitive p = cs.maker.make();      // fresh geometry
        Primitive again = cs.maker.make();  // same parameters: from the cache (unless GEOMETRY_NOT_SHARED)
        StringBuilder b = new StringBuilder("{");
        b.append("\"name\":").append(str(cs.name));
        b.append(",\"class\":").append(str(cs.kind));
        b.append(",\"ctor\":").append(str(cs.ctor));
        b.append(",\"args\":[");
        for (int i = 0; i < cs.args.length; i++) {
            if (i > 0) b.append(',');
            b.append(arg(cs.args[i]));
        }
        b.append(']');
        b.append(",\"primitiveFlags\":").append(p.getPrimitiveFlags());
        b.append(",\"numTriangles\":").append(p.getNumTriangles());
        b.append(",\"numVertices\":").append(p.getNumVertices());
        b.append(",\"cachedNumTriangles\":").append(again.getNumTriangles());
        b.append(",\"cachedNumVertices\":").append(again.getNumVertices());
        b.append(",\"numChildren\":").append(p.numChildren());
        b.append(",\"caps\":").append(caps(p));
        b.append(",\"bounds\":").append(bounds(p.getBounds()));
        if (p instanceof Box) {
            Box x = (Box) p;
            b.append(",\"dims\":[").append(f(x.getXdimension())).append(',').append(f(x.getYdimension()))
                    .append(',').append(f(x.getZdimension())).append(']');
        } else if (p instanceof Cone) {
            Cone x = (Cone) p;
            b.append(",\"radius\":").append(f(x.getRadius())).append(",\"height\":").append(f(x.getHeight()))
                    .append(",\"xdivisions\":").append(x.getXdivisions()).append(",\"ydivisions\":").append(x.getYdivisions());
        } else if (p instanceof Cylinder) {
            Cylinder x = (Cylinder) p;
            b.append(",\"radius\":").append(f(x.getRadius())).append(",\"height\":").append(f(x.getHeight()))
                    .append(",\"xdivisions\":").append(x.getXdivisions()).append(",\"ydivisions\":").append(x.getYdivisions());
        } else if (p instanceof Sphere) {
            Sphere x = (Sphere) p;
            b.append(",\"radius\":").append(f(x.getRadius())).append(",\"divisions\":").append(x.getDivisions());
        }
        Appearance ap0 = p.getAppearance(0);
        b.append(",\"appearanceSharedByParts\":");
        boolean shared = true;
        for (int i = 0; i < partCount(cs.kind); i++) shared &= p.getAppearance(i) == ap0;
        b.append(shared);
        Material m = ap0.getMaterial();
        b.append(",\"material\":{\"ambient\":").append(color(m, 0)).append(",\"emissive\":").append(color(m, 1))
                .append(",\"diffuse\":").append(color(m, 2)).append(",\"specular\":").append(color(m, 3))
                .append(",\"shininess\":").append(f(m.getShininess()))
                .append(",\"lightingEnable\":").append(m.getLightingEnable()).append('}');
        b.append(",\"shapeOutOfRange\":").append(p.getShape(partCount(cs.kind)) == null);
        b.append(",\"parts\":[");
        for (int i = 0; i < partCount(cs.kind); i++) {
            Shape3D s = p.getShape(i);
            Shape3D s2 = again.getShape(i);
            if (i > 0) b.append(',');
            b.append("{\"part\":").append(i);
            b.append(",\"shapeCaps\":").append(caps(s));
            b.append(",\"bounds\":").append(bounds(s.getBounds()));
            boolean sameGeom = s.numGeometries() == s2.numGeometries();
            for (int k = 0; sameGeom && k < s.numGeometries(); k++) sameGeom = s.getGeometry(k) == s2.getGeometry(k);
            b.append(",\"geometrySharedWithSecond\":").append(sameGeom);
            b.append(",\"geometries\":[");
            for (int k = 0; k < s.numGeometries(); k++) {
                if (k > 0) b.append(',');
                b.append(geometry(s.getGeometry(k)));
            }
            b.append("]}");
        }
        b.append("]}");
        return b.toString();
    }

    /** Facts about the shared-geometry cache, each as name -> value. */
    static String cacheFacts() {
        StringBuilder b = new StringBuilder("{");
        // 1. Cone CAP and Cylinder BOTTOM use the same cache key (BOTTOM_DISK, r, r, -h/2, xdiv, xdiv, flags).
        Primitive.clearGeometryCache();
        Cone cone = new Cone(1f, 2f);
        Cylinder cyl = new Cylinder(1f, 2f);
        b.append("\"coneCapIsCylinderBottom\":")
                .append(cone.getShape(Cone.CAP).getGeometry() == cyl.getShape(Cylinder.BOTTOM).getGeometry());
        b.append(",\"cylinderAfterConeNumVertices\":").append(cyl.getNumVertices());
        b.append(",\"cylinderAfterConeNumTriangles\":").append(cyl.getNumTriangles());
        // 2. The Sphere key holds the divisions as given, not rounded.
        Primitive.clearGeometryCache();
        Sphere s15 = new Sphere(1f, N, 15);
        Sphere s16 = new Sphere(1f, N, 16);
        b.append(",\"sphere15Is16\":").append(s15.getShape().getGeometry() == s16.getShape().getGeometry());
        b.append(",\"sphere15NumTriangles\":").append(s15.getNumTriangles());
        // 3. clearGeometryCache: a new primitive gets new geometry, the old ones keep theirs.
        Primitive.clearGeometryCache();
        Sphere before = new Sphere(1f);
        Primitive.clearGeometryCache();
        Sphere after = new Sphere(1f);
        b.append(",\"clearedSphereShares\":").append(before.getShape().getGeometry() == after.getShape().getGeometry());
        // 4. GEOMETRY_NOT_SHARED: neither stored nor looked up.
        Primitive.clearGeometryCache();
        Box ns1 = new Box(1f, 1f, 1f, N | NOSHARE, null);
        Box ns2 = new Box(1f, 1f, 1f, N | NOSHARE, null);
        Box plain = new Box(1f, 1f, 1f, N, null);
        b.append(",\"notSharedBoxesShare\":").append(ns1.getShape(0).getGeometry() == ns2.getShape(0).getGeometry());
        b.append(",\"plainBoxAfterNotSharedNumVertices\":").append(plain.getNumVertices());
        // 5. Different flags: different geometry.
        Primitive.clearGeometryCache();
        Box f1 = new Box(1f, 1f, 1f, N, null);
        Box f2 = new Box(1f, 1f, 1f, N | MODIFY, null);
        b.append(",\"differentFlagsShare\":").append(f1.getShape(0).getGeometry() == f2.getShape(0).getGeometry());
        // 6. Two boxes with different dims do not share.
        Primitive.clearGeometryCache();
        Box d1 = new Box(1f, 1f, 1f, N, null);
        Box d2 = new Box(1f, 1f, 2f, N, null);
        b.append(",\"differentDimsShare\":").append(d1.getShape(0).getGeometry() == d2.getShape(0).getGeometry());
        // 7. Box faces within one box are different geometries.
        b.append(",\"boxFacesDistinct\":").append(d1.getShape(0).getGeometry() != d1.getShape(1).getGeometry());
        // 8. A second, different appearance per part.
        Appearance custom = new Appearance();
        Cone c2 = new Cone(1f, 2f, N | MODIFY, custom);
        b.append(",\"customAppearanceKept\":").append(c2.getAppearance(Cone.BODY) == custom && c2.getAppearance(Cone.CAP) == custom);
        b.append(",\"getAppearanceBadPartIsNull\":").append(c2.getAppearance(5) == null);
        b.append(",\"getAppearanceNoArgIsPart0\":").append(c2.getAppearance() == custom);
        return b.append('}').toString();
    }

    public static void main(String[] argv) throws Exception {
        String out = argv.length > 0 ? argv[0] : null;
        Writer w = out == null ? new OutputStreamWriter(System.out, StandardCharsets.UTF_8)
                : new OutputStreamWriter(new FileOutputStream(out), StandardCharsets.UTF_8);
        PrintWriter pw = new PrintWriter(w);
        Map<?, ?> props = VirtualUniverse.getProperties();
        pw.print("{\"generator\":\"tools/java3d_dump/DumpPrimitives.java\"");
        pw.print(",\"java3dVersion\":" + str(String.valueOf(props.get("j3d.version"))));
        pw.print(",\"javaVersion\":" + str(System.getProperty("java.version")));
        pw.print(",\"flags\":{\"GENERATE_NORMALS\":" + N + ",\"GENERATE_TEXTURE_COORDS\":" + T
                + ",\"GENERATE_NORMALS_INWARD\":" + IN + ",\"GENERATE_TEXTURE_COORDS_Y_UP\":" + YUP
                + ",\"GEOMETRY_NOT_SHARED\":" + NOSHARE + ",\"ENABLE_GEOMETRY_PICKING\":" + PICK
                + ",\"ENABLE_APPEARANCE_MODIFY\":" + MODIFY + "}");
        pw.print(",\"parts\":{\"Box\":[" + Box.FRONT + "," + Box.BACK + "," + Box.RIGHT + "," + Box.LEFT + ","
                + Box.TOP + "," + Box.BOTTOM + "],\"Cone\":[" + Cone.BODY + "," + Cone.CAP + "],\"Cylinder\":["
                + Cylinder.BODY + "," + Cylinder.TOP + "," + Cylinder.BOTTOM + "],\"Sphere\":[" + Sphere.BODY + "]}");
        pw.print(",\"cache\":" + cacheFacts());
        pw.print(",\"cases\":[\n");
        List<Case> cs = cases();
        for (int i = 0; i < cs.size(); i++) {
            if (i > 0) pw.print(",\n");
            pw.print(dumpCase(cs.get(i)));
        }
        pw.print("\n]}\n");
        pw.flush();
        pw.close();
    }
}
