#!/usr/bin/env python3
# Fills translations/mvreid_it.ts from the Italian phrase book below (run after lupdate) and
# marks the English catalogue's plural forms. Fails if any source text has no translation.
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

IT = {
    "mvreid studio: multi-view people re-identification": "mvreid studio: re-identificazione di persone multi-vista",
    "Show the cameras of a calibration file.": "Mostra le telecamere di un file di calibrazione.",
    "Only these camera ids (comma separated).": "Solo queste telecamere (identificativi separati da virgole).",
    "Open a dataset folder.": "Apre la cartella di un dataset.",
    "Show this frame-set index.": "Mostra il frame-set con questo indice.",
    "Open the built-in demo folder.": "Apre la cartella della demo integrata.",
    "Render into a PNG file and exit.": "Disegna in un file PNG ed esce.",
    "With --screenshot: only this panel (%1).": "Con --screenshot: solo questo pannello (%1).",
    "User interface language (en, it); default: the system's.": "Lingua dell'interfaccia (en, it); predefinita: quella del sistema.",
    "Window size for --screenshot, WxH.": "Dimensione della finestra per --screenshot, LxA.",
    "Place %1": "Posiziona %1",
    "Clear %1": "Cancella %1",
    "Toggle visibility of %1": "Cambia la visibilità di %1",
    "Swap left and right": "Scambia sinistra e destra",
    "Copy %n annotation(s) from the previous frame-set": ("Copia %n annotazione dal frame-set precedente",
                                                          "Copia %n annotazioni dal frame-set precedente"),
    "Assign identity %1": "Assegna l'identità %1",
    "Accept proposed %1": "Accetta %1 proposto",
    "loading...": "caricamento...",
    "%1 (%2 px)": "%1 (%2 px)",
    "Filter (index, state: annotated, fused, matched)": "Filtro (indice, stato: annotato, fuso, confrontato)",
    "Frame-set": "Frame-set",
    "Time (s)": "Tempo (s)",
    "State": "Stato",
    "annotated (%n view(s))": ("annotato (%n vista)", "annotato (%n viste)"),
    "fused": "fuso",
    "matched": "confrontato",
    "mvreid studio": "mvreid studio",
    "Saved %1": "Salvato %1",
    "Autosave failed: %1": "Salvataggio automatico non riuscito: %1",
    "Frame-sets": "Frame-set",
    "3D scene": "Scena 3D",
    "Person identity being annotated": "Identità della persona che si sta annotando",
    "Sequence mode (arm the next joint after placing)": "Modalità sequenza (dopo il posizionamento arma il giunto successivo)",
    "Person": "Persona",
    "Joint": "Giunto",
    "Annotation": "Annotazione",
    "History": "Cronologia",
    "&File": "&File",
    "&Open dataset...": "&Apri dataset...",
    "Open dataset folder": "Apri la cartella del dataset",
    "Cannot open dataset": "Impossibile aprire il dataset",
    "Open &calibration...": "Apri &calibrazione...",
    "Open calibration": "Apri calibrazione",
    "Calibrations (*.json *.yaml *.yml *.txt);;All files (*)": "Calibrazioni (*.json *.yaml *.yml *.txt);;Tutti i file (*)",
    "Cannot open calibration": "Impossibile aprire la calibrazione",
    "Recent datasets": "Dataset recenti",
    "&Save annotations": "&Salva annotazioni",
    "&Quit": "&Esci",
    "&Edit": "&Modifica",
    "&Undo": "&Annulla",
    "&Redo": "&Ripeti",
    "&Delete joint": "&Elimina giunto",
    "Toggle &visible/occluded": "Alterna &visibile/occluso",
    "Swap &left and right": "Scambia &sinistra e destra",
    "&Accept proposed joint": "A&ccetta il giunto proposto",
    "&Copy from previous frame-set": "&Copia dal frame-set precedente",
    "Copied %n annotation(s)": ("Copiata %n annotazione", "Copiate %n annotazioni"),
    "&View": "&Visualizza",
    "Best detection (PBD)": "Migliore rilevamento (PBD)",
    "Fused skeleton": "Scheletro fuso",
    "All candidates": "Tutti i candidati",
    "Ground truth": "Verità di riferimento",
    "&Fit views": "&Adatta le viste",
    "&Reset 3D view": "&Ripristina la vista 3D",
    "&Next frame-set": "Frame-set &successivo",
    "&Previous frame-set": "Frame-set &precedente",
    "&Run": "&Esegui",
    "&Help": "&Aiuto",
    "&Keyboard shortcuts": "&Scorciatoie da tastiera",
    "&About mvreid studio": "&Informazioni su mvreid studio",
    "About mvreid studio": "Informazioni su mvreid studio",
    "<b>mvreid studio %1</b><br>People re-identification in calibrated multi-camera networks.<br><br>Qt %2<br>VTK %3<br>PCL %4<br>OpenCV %5":
        "<b>mvreid studio %1</b><br>Re-identificazione di persone in reti di telecamere calibrate.<br><br>Qt %2<br>VTK %3<br>PCL %4<br>OpenCV %5",
    "<table><tr><td><b>Page Down, Right</b></td><td>next frame-set</td></tr><tr><td><b>Page Up, Left</b></td><td>previous frame-set</td></tr><tr><td><b>Click</b></td><td>place the armed joint</td></tr><tr><td><b>Drag</b></td><td>move a joint</td></tr><tr><td><b>Delete</b></td><td>clear the armed joint in the current view</td></tr><tr><td><b>V</b></td><td>toggle visible/occluded</td></tr><tr><td><b>M</b></td><td>swap left and right</td></tr><tr><td><b>A</b></td><td>accept the proposed joint in the other views</td></tr><tr><td><b>Ctrl+Z, Ctrl+Shift+Z</b></td><td>undo, redo</td></tr><tr><td><b>Wheel, right drag</b></td><td>zoom, pan a view</td></tr><tr><td><b>F</b></td><td>fit the views</td></tr><tr><td><b>Double click</b></td><td>enlarge a view / back to the grid</td></tr><tr><td><b>Home</b></td><td>reset the 3D view</td></tr></table>":
        "<table><tr><td><b>Pag giù, Destra</b></td><td>frame-set successivo</td></tr><tr><td><b>Pag su, Sinistra</b></td><td>frame-set precedente</td></tr><tr><td><b>Clic</b></td><td>posiziona il giunto armato</td></tr><tr><td><b>Trascina</b></td><td>sposta un giunto</td></tr><tr><td><b>Canc</b></td><td>cancella il giunto armato nella vista corrente</td></tr><tr><td><b>V</b></td><td>alterna visibile/occluso</td></tr><tr><td><b>M</b></td><td>scambia sinistra e destra</td></tr><tr><td><b>A</b></td><td>accetta il giunto proposto nelle altre viste</td></tr><tr><td><b>Ctrl+Z, Ctrl+Maiusc+Z</b></td><td>annulla, ripeti</td></tr><tr><td><b>Rotellina, trascinamento destro</b></td><td>zoom, sposta una vista</td></tr><tr><td><b>F</b></td><td>adatta le viste</td></tr><tr><td><b>Doppio clic</b></td><td>ingrandisce una vista / torna alla griglia</td></tr><tr><td><b>Home</b></td><td>ripristina la vista 3D</td></tr></table>",
    "Keyboard shortcuts": "Scorciatoie da tastiera",
    "%1 - mvreid studio": "%1 - mvreid studio",
    "Opened calibration %1": "Aperta la calibrazione %1",
    "Opened dataset %1": "Aperto il dataset %1",
    "No demo dataset in %1 and no Panoptic demo calibration at %2": "Nessun dataset demo in %1 e nessuna calibrazione demo Panoptic in %2",
    "Cannot read image %1": "Impossibile leggere l'immagine %1",
    "Frame-set %1": "Frame-set %1",
    "No frame-set": "Nessun frame-set",
    "Camera %1": "Telecamera %1",
    "Mark %1 of %2": "Segna %1 di %2",
    "View": "Vista",
    "Accepted %n proposal(s)": ("Accettata %n proposta", "Accettate %n proposte"),
    "Best detections": "Migliori rilevamenti",
    "Parts-cluster centroids": "Centroidi dei gruppi di parti",
    "Minimum reprojection error (MRE)": "Minimo errore di riproiezione (MRE)",
    "Flip-aware (also try left/right exchanged)": "Con scambio (prova anche sinistra/destra scambiate)",
    "Robust (drop a dominating view)": "Robusto (scarta una vista dominante)",
    "Simulated (from the annotations)": "Simulato (dalle annotazioni)",
    "Parts-based detector (PBD)": "Rilevatore basato su parti (PBD)",
    "PARSE_model.mat": "PARSE_model.mat",
    "Browse...": "Sfoglia...",
    "Parts model": "Modello delle parti",
    "MATLAB models (*.mat)": "Modelli MATLAB (*.mat)",
    "Method": "Metodo",
    "Candidates per view (k)": "Candidati per vista (k)",
    "Detector": "Rilevatore",
    "Model": "Modello",
    "Run on selected frame-sets": "Esegui sui frame-set selezionati",
    "Cancel": "Annulla",
    "PBD error (px)": "Errore PBD (px)",
    "Fused error (px)": "Errore fuso (px)",
    "MRE reprojection (px)": "Riproiezione MRE (px)",
    "The parts-based detector needs a model file.": "Il rilevatore basato su parti richiede un file di modello.",
    "Running on %n frame-set(s)...": ("Esecuzione su %n frame-set...", "Esecuzione su %n frame-set..."),
    "Cancelled.": "Annullato.",
    "Failed: %1": "Non riuscito: %1",
    "Pose error per picture (eq. 4.1)": "Errore di posa per immagine (eq. 4.1)",
    "Single-camera best detection": "Miglior rilevamento a telecamera singola",
    "Fused (%1)": "Fuso (%1)",
    "MRE reprojection error": "Errore di riproiezione MRE",
    "Picture": "Immagine",
    "Error (px)": "Errore (px)",
    "%1 pictures in %2 frame-set(s); mean pose error: single camera %3 px, fused %4 px":
        "%1 immagini in %2 frame-set; errore di posa medio: telecamera singola %3 px, fuso %4 px",
    "Fusion": "Fusione",
    "&Fusion on selected frame-sets": "&Fusione sui frame-set selezionati",
    "&Cancel": "&Annulla",
    "Matching": "Confronto",
    "&Matching": "&Confronto",
    "Descriptor default": "Predefinita del descrittore",
    "Skeleton parts matching (SPM)": "Confronto per parti dello scheletro (SPM)",
    "Full skeleton matching (FSM)": "Confronto dello scheletro intero (FSM)",
    "FSM, same camera": "FSM, stessa telecamera",
    "Annotated skeletons": "Scheletri annotati",
    "Fused skeletons (last fusion run)": "Scheletri fusi (ultima fusione)",
    "Gallery frame-sets, e.g. 0 or 0-2,5, or per person p1=0;p2=3": "Frame-set della galleria, ad es. 0 oppure 0-2,5, o per persona p1:0;p2:3",
    "Descriptors": "Descrittori",
    "Distance": "Distanza",
    "Strategy": "Strategia",
    "Skeletons": "Scheletri",
    "Gallery": "Galleria",
    "Theta": "Theta",
    "Upper torso": "Busto superiore",
    "Arms": "Braccia",
    "Hands": "Mani",
    "Lower torso": "Busto inferiore",
    "Legs": "Gambe",
    "Feet": "Piedi",
    "From detection rates": "Dai tassi di rilevamento",
    "Run matching": "Esegui il confronto",
    "Rank-1 (%)": "Rango 1 (%)",
    "nAUC (%)": "nAUC (%)",
    "mAP (%)": "mAP (%)",
    "Queries": "Interrogazioni",
    "Choose at least one descriptor.": "Scegli almeno un descrittore.",
    "Matching...": "Confronto in corso...",
    "%n method(s) evaluated": ("%n metodo valutato", "%n metodi valutati"),
    "Cumulative matching characteristic": "Caratteristica cumulativa di corrispondenza (CMC)",
    "Rank": "Rango",
    "Recognition rate (%)": "Tasso di riconoscimento (%)",
    "#%1": "#%1",
    "absent": "assente",
    "Before --screenshot: run fusion and/or matching (comma separated) on all frame-sets.":
        "Prima di --screenshot: esegue fusione e/o confronto (separati da virgole) su tutti i frame-set.",
    "Head": "Testa",
    "Neck": "Collo",
    "Right shoulder": "Spalla destra",
    "Right elbow": "Gomito destro",
    "Right wrist": "Polso destro",
    "Left shoulder": "Spalla sinistra",
    "Left elbow": "Gomito sinistro",
    "Left wrist": "Polso sinistro",
    "Right hip": "Anca destra",
    "Right knee": "Ginocchio destro",
    "Right ankle": "Caviglia destra",
    "Left hip": "Anca sinistra",
    "Left knee": "Ginocchio sinistro",
    "Left ankle": "Caviglia sinistra",
}

EN_PLURALS = {
    "%n method(s) evaluated": ("%n method evaluated", "%n methods evaluated"),
    "Running on %n frame-set(s)...": ("Running on %n frame-set...", "Running on %n frame-sets..."),
    "Copy %n annotation(s) from the previous frame-set": ("Copy %n annotation from the previous frame-set",
                                                          "Copy %n annotations from the previous frame-set"),
    "annotated (%n view(s))": ("annotated (%n view)", "annotated (%n views)"),
    "Copied %n annotation(s)": ("Copied %n annotation", "Copied %n annotations"),
    "Accepted %n proposal(s)": ("Accepted %n proposal", "Accepted %n proposals"),
}


def fill(path, table, plurals_only):
    tree = ET.parse(path)
    missing = []
    for message in tree.getroot().iter("message"):
        source = message.find("source").text
        translation = message.find("translation")
        value = table.get(source)
        if value is None:
            if not plurals_only:
                missing.append(source)
            continue
        translation.attrib.pop("type", None)
        for child in list(translation):
            translation.remove(child)
        if message.get("numerus") == "yes":
            translation.text = None
            for form in value:
                ET.SubElement(translation, "numerusform").text = form
        else:
            translation.text = value
    tree.write(path, encoding="utf-8", xml_declaration=True)
    return missing


here = Path(__file__).resolve().parent
missing = fill(here / "mvreid_it.ts", IT, False)
fill(here / "mvreid_en.ts", EN_PLURALS, True)
if missing:
    sys.exit("untranslated: " + "; ".join(missing))
