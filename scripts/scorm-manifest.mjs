// The SCORM package's manifest (imsmanifest.xml) for 1.2 and 2004 4th Edition, and the launch
// link's parameters. Pure, so tests/unit/scorm.test.ts checks it; scripts/build-scorm.mjs
// writes it. The exercise set and the pass mark travel in the item's `parameters` attribute
// (a query, which LMSs keep, unlike a hash); the page reads them as link keys.

/** The gallery's ray cases, the ones an exercise set may name (as web/src/state/settings.ts). */
import CASES from "../web/src/cases/cases.json" with { type: "json" };

export const EXERCISE_CASES = CASES.filter((c) => c.mode === "ray").map((c) => c.name);

const escape = (s) =>
  String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&apos;" })[c]);

/**
 * Checks a teacher's choice and returns the launch query (`?scorm=1&questions=…&pass=…`).
 * @param {{ questions?: number, pass?: number, cases?: string[] }} set
 */
export function launchParameters({ questions, pass = 0.8, cases } = {}) {
  if (cases !== undefined) {
    if (cases.length === 0) throw new Error("cases: name at least one case");
    const bad = cases.find((name) => !EXERCISE_CASES.includes(name));
    if (bad !== undefined) throw new Error(`cases: “${bad}” is not one of ${EXERCISE_CASES.join(", ")}`);
  }
  const count = questions ?? (cases ? cases.length : 10);
  if (!Number.isInteger(count) || count < 1 || count > 100) throw new Error("questions: a whole number from 1 to 100");
  if (!Number.isFinite(pass) || pass < 0 || pass > 1) throw new Error("pass: a fraction from 0 to 1, such as 0.8");
  const params = [`scorm=1`, `questions=${count}`, `pass=${pass}`];
  if (cases) params.push(`cases=${cases.join(",")}`);
  return `?${params.join("&")}`;
}

/**
 * The launch URL an LMS builds from a resource's href and an item's parameters (the ADL rule:
 * a leading "?" becomes "&" when the href has a query already).
 * @param {string} href @param {string} parameters
 */
export function launchUrl(href, parameters) {
  if (!parameters) return href;
  const p = parameters.startsWith("?") || parameters.startsWith("#") ? parameters : `?${parameters}`;
  return href.includes("?") && p.startsWith("?") ? `${href}&${p.slice(1)}` : `${href}${p}`;
}

/**
 * @param {{ version: "1.2" | "2004", title: string, parameters: string, pass: number,
 *   files: string[], href?: string, identifier?: string }} options
 * @returns {string} the manifest's XML
 */
export function manifest({ version, title, parameters, pass, files, href = "index.html", identifier = "raytri-lab" }) {
  const fileList = files.map((f) => `      <file href="${escape(f)}"/>`).join("\n");
  if (version === "1.2")
    return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${escape(identifier)}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>${escape(title)}</title>
      <item identifier="exercise" identifierref="lab" isvisible="true" parameters="${escape(parameters)}">
        <title>${escape(title)}</title>
        <adlcp:masteryscore>${Math.round(pass * 100)}</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="lab" type="webcontent" adlcp:scormtype="sco" href="${escape(href)}">
${fileList}
    </resource>
  </resources>
</manifest>
`;
  if (version !== "2004") throw new Error(`unknown SCORM version ${version}`);
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${escape(identifier)}" version="1"
  xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>${escape(title)}</title>
      <item identifier="exercise" identifierref="lab" isvisible="true" parameters="${escape(parameters)}">
        <title>${escape(title)}</title>
        <imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="pass-mark" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>${pass}</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="lab" type="webcontent" adlcp:scormType="sco" href="${escape(href)}">
${fileList}
    </resource>
  </resources>
</manifest>
`;
}
