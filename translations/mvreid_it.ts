<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="it_IT">
<context>
    <name>QObject</name>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: impossibile scrivere (%2)</translation>
    </message>
</context>
<context>
    <name>joint initials</name>
    <message>
        <source>H</source>
        <translation>T</translation>
    </message>
    <message>
        <source>N</source>
        <translation>C</translation>
    </message>
    <message>
        <source>RS</source>
        <translation>SD</translation>
    </message>
    <message>
        <source>RE</source>
        <translation>GD</translation>
    </message>
    <message>
        <source>RW</source>
        <translation>PD</translation>
    </message>
    <message>
        <source>LS</source>
        <translation>SS</translation>
    </message>
    <message>
        <source>LE</source>
        <translation>GS</translation>
    </message>
    <message>
        <source>LW</source>
        <translation>PS</translation>
    </message>
    <message>
        <source>RH</source>
        <translation>AD</translation>
    </message>
    <message>
        <source>RK</source>
        <translation>GiD</translation>
    </message>
    <message>
        <source>RA</source>
        <translation>CD</translation>
    </message>
    <message>
        <source>LH</source>
        <translation>AS</translation>
    </message>
    <message>
        <source>LK</source>
        <translation>GiS</translation>
    </message>
    <message>
        <source>LA</source>
        <translation>CS</translation>
    </message>
</context>
<context>
    <name>joints</name>
    <message>
        <source>Head</source>
        <translation>Testa</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>Collo</translation>
    </message>
    <message>
        <source>Right shoulder</source>
        <translation>Spalla destra</translation>
    </message>
    <message>
        <source>Right elbow</source>
        <translation>Gomito destro</translation>
    </message>
    <message>
        <source>Right wrist</source>
        <translation>Polso destro</translation>
    </message>
    <message>
        <source>Left shoulder</source>
        <translation>Spalla sinistra</translation>
    </message>
    <message>
        <source>Left elbow</source>
        <translation>Gomito sinistro</translation>
    </message>
    <message>
        <source>Left wrist</source>
        <translation>Polso sinistro</translation>
    </message>
    <message>
        <source>Right hip</source>
        <translation>Anca destra</translation>
    </message>
    <message>
        <source>Right knee</source>
        <translation>Ginocchio destro</translation>
    </message>
    <message>
        <source>Right ankle</source>
        <translation>Caviglia destra</translation>
    </message>
    <message>
        <source>Left hip</source>
        <translation>Anca sinistra</translation>
    </message>
    <message>
        <source>Left knee</source>
        <translation>Ginocchio sinistro</translation>
    </message>
    <message>
        <source>Left ankle</source>
        <translation>Caviglia sinistra</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>mvreid studio: multi-view people re-identification</source>
        <translation>mvreid studio: re-identificazione di persone multi-vista</translation>
    </message>
    <message>
        <source>Show the cameras of a calibration file.</source>
        <translation>Mostra le telecamere di un file di calibrazione.</translation>
    </message>
    <message>
        <source>Only these camera ids (comma separated).</source>
        <translation>Solo queste telecamere (identificativi separati da virgole).</translation>
    </message>
    <message>
        <source>Open a dataset folder.</source>
        <translation>Apre la cartella di un dataset.</translation>
    </message>
    <message>
        <source>Show this frame-set index.</source>
        <translation>Mostra il frame-set con questo indice.</translation>
    </message>
    <message>
        <source>Open the built-in demo folder.</source>
        <translation>Apre la cartella della demo integrata.</translation>
    </message>
    <message>
        <source>Render into a PNG file and exit.</source>
        <translation>Disegna in un file PNG ed esce.</translation>
    </message>
    <message>
        <source>With --screenshot: only this panel (%1).</source>
        <translation>Con --screenshot: solo questo pannello (%1).</translation>
    </message>
    <message>
        <source>User interface language (en, it); default: the system's.</source>
        <translation>Lingua dell'interfaccia (en, it); predefinita: quella del sistema.</translation>
    </message>
    <message>
        <source>Window size for --screenshot, WxH.</source>
        <translation>Dimensione della finestra per --screenshot, LxA.</translation>
    </message>
    <message>
        <source>Before --screenshot: run fusion and/or matching (comma separated) on all frame-sets.</source>
        <translation>Prima di --screenshot: esegue fusione e/o confronto (separati da virgole) su tutti i frame-set.</translation>
    </message>
    <message>
        <source>With --dataset: open these fusion results files (mvreid fuse --output); more may follow as arguments.</source>
        <translation>Con --dataset: apre questi file di risultati della fusione (mvreid fuse --output); altri possono seguire come argomenti.</translation>
    </message>
    <message>
        <source>More results files for --results.</source>
        <translation>Altri file di risultati per --results.</translation>
    </message>
</context>
<context>
    <name>mvreid::AnnotationController</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>Undo the last edit and go to where it was made</source>
        <translation>Annulla l'ultima modifica e va dove è stata fatta</translation>
    </message>
    <message>
        <source>Undone: %1</source>
        <translation>Annullato: %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ripeti</translation>
    </message>
    <message>
        <source>Redone: %1</source>
        <translation>Ripetuto: %1</translation>
    </message>
    <message>
        <source>&amp;Delete joint</source>
        <translation>&amp;Elimina giunto</translation>
    </message>
    <message>
        <source>Toggle &amp;visible/occluded</source>
        <translation>Alterna &amp;visibile/occluso</translation>
    </message>
    <message>
        <source>Swap &amp;left and right</source>
        <translation>Scambia &amp;sinistra e destra</translation>
    </message>
    <message>
        <source>&amp;Accept proposed joint</source>
        <translation>A&amp;ccetta il giunto proposto</translation>
    </message>
    <message>
        <source>Accept proposals in this &amp;view</source>
        <translation>Accetta le proposte in questa &amp;vista</translation>
    </message>
    <message>
        <source>Accept proposals in &amp;every view</source>
        <translation>Accetta le proposte in &amp;ogni vista</translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s) in every view</source>
        <translation><numerusform>Accettata %n articolazione proposta in ogni vista</numerusform><numerusform>Accettate %n articolazioni proposte in ogni vista</numerusform></translation>
    </message>
    <message>
        <source>Add &amp;person</source>
        <translation>Aggiungi &amp;persona</translation>
    </message>
    <message>
        <source>Assign &amp;identity</source>
        <translation>Assegna &amp;identità</translation>
    </message>
    <message>
        <source>&amp;Copy from previous frame-set</source>
        <translation>&amp;Copia dal frame-set precedente</translation>
    </message>
    <message numerus="yes">
        <source>Copied %n joint(s) from the previous frame-set</source>
        <translation><numerusform>Copiata %n articolazione dal frame-set precedente</numerusform><numerusform>Copiate %n articolazioni dal frame-set precedente</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%1; %n left out for their warning</source>
        <translation><numerusform>%1; %n esclusa per il suo avviso</numerusform><numerusform>%1; %n escluse per il loro avviso</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Assigned identity %1 in %n view(s)</source>
        <translation><numerusform>Identità %1 assegnata in %n vista</numerusform><numerusform>Identità %1 assegnata in %n viste</numerusform></translation>
    </message>
    <message>
        <source>Detection picked: choose its identity and press I, or add a person from it (P)</source>
        <translation>Rilevamento scelto: scegli la sua identità e premi I, o aggiungi da esso una persona (P)</translation>
    </message>
    <message>
        <source>Accepted the proposal</source>
        <translation>Proposta accettata</translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s)</source>
        <translation><numerusform>Accettata %n articolazione proposta</numerusform><numerusform>Accettate %n articolazioni proposte</numerusform></translation>
    </message>
</context>
<context>
    <name>mvreid::AnnotationHistoryView</name>
    <message>
        <source>Select an entry to undo or redo up to it</source>
        <translation>Seleziona una voce per annullare o ripetere fino a essa</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;aperto&gt;</translation>
    </message>
</context>
<context>
    <name>mvreid::AnnotationPanel</name>
    <message>
        <source>People: the person being annotated; the colour is theirs in every view</source>
        <translation>Persone: la persona che si annota; il colore è il suo in ogni vista</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Aggiungi</translation>
    </message>
    <message>
        <source>Add a person and annotate them (P)</source>
        <translation>Aggiunge una persona per annotarla (P)</translation>
    </message>
    <message>
        <source>From detection</source>
        <translation>Da rilevamento</translation>
    </message>
    <message>
        <source>A new person whose annotation is the detection picked with Shift+click</source>
        <translation>Una nuova persona annotata con il rilevamento scelto con Maiusc+clic</translation>
    </message>
    <message>
        <source>Merge...</source>
        <translation>Unisci...</translation>
    </message>
    <message>
        <source>Make every annotation of this person another person's</source>
        <translation>Fa di ogni annotazione di questa persona un'annotazione di un'altra</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Rimuovi</translation>
    </message>
    <message>
        <source>Remove this person and their annotations</source>
        <translation>Rimuove questa persona e le sue annotazioni</translation>
    </message>
    <message>
        <source>shown instead of the id</source>
        <translation>mostrato al posto dell'identificativo</translation>
    </message>
    <message>
        <source>clothing, role: what tells them apart</source>
        <translation>abiti, ruolo: ciò che la distingue</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Descrizione</translation>
    </message>
    <message>
        <source>Identity</source>
        <translation>Identità</translation>
    </message>
    <message>
        <source>Identity to give the current person's annotation</source>
        <translation>Identità da dare all'annotazione della persona corrente</translation>
    </message>
    <message>
        <source>Assign identity</source>
        <translation>Assegna identità</translation>
    </message>
    <message>
        <source>Give the current annotation the chosen identity (I)</source>
        <translation>Dà all'annotazione corrente l'identità scelta (I)</translation>
    </message>
    <message>
        <source>in every view</source>
        <translation>in ogni vista</translation>
    </message>
    <message>
        <source>Assign in every view of the frame-set, not only the current one</source>
        <translation>Assegna in ogni vista del frame-set, non solo in quella corrente</translation>
    </message>
    <message>
        <source>Sequence mode</source>
        <translation>Modalità sequenza</translation>
    </message>
    <message>
        <source>After each click, arm the next joint still missing in that view</source>
        <translation>Dopo ogni clic arma il giunto successivo ancora mancante in quella vista</translation>
    </message>
    <message>
        <source>Carry forward</source>
        <translation>Riporta avanti</translation>
    </message>
    <message>
        <source>Propose the previous frame-set's skeleton for the joints this one cannot triangulate yet</source>
        <translation>Propone lo scheletro del frame-set precedente per i giunti che questo non può ancora triangolare</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Proposals whose marks disagree by more than this are drawn as warnings and left out of Accept all</source>
        <translation>Le proposte i cui punti discordano più di così sono disegnate come avvisi ed escluse da Accetta tutte</translation>
    </message>
    <message>
        <source>Warn above</source>
        <translation>Avviso oltre</translation>
    </message>
    <message>
        <source>● placed, ◐ occluded, ○ proposed, ! proposed with a warning, · missing, ✕ no image; click a cell to arm the joint in that view</source>
        <translation>● posizionato, ◐ occluso, ○ proposto, ! proposto con un avviso, · mancante, ✕ nessuna immagine; un clic su una cella arma il giunto in quella vista</translation>
    </message>
    <message>
        <source>Accept (A)</source>
        <translation>Accetta (A)</translation>
    </message>
    <message>
        <source>This view</source>
        <translation>Questa vista</translation>
    </message>
    <message>
        <source>Accept every proposal of this person in the current view (Ctrl+A)</source>
        <translation>Accetta ogni proposta di questa persona nella vista corrente (Ctrl+A)</translation>
    </message>
    <message>
        <source>Every view</source>
        <translation>Ogni vista</translation>
    </message>
    <message>
        <source>Accept every proposal of this person in every view (Shift+A)</source>
        <translation>Accetta ogni proposta di questa persona in ogni vista (Maiusc+A)</translation>
    </message>
    <message>
        <source>Added a person from the detection</source>
        <translation>Aggiunta una persona dal rilevamento</translation>
    </message>
    <message>
        <source>Accepted the proposal</source>
        <translation>Proposta accettata</translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s)</source>
        <translation><numerusform>Accettata %n articolazione proposta</numerusform><numerusform>Accettate %n articolazioni proposte</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s) in every view</source>
        <translation><numerusform>Accettata %n articolazione proposta in ogni vista</numerusform><numerusform>Accettate %n articolazioni proposte in ogni vista</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Assigned identity %1 in %n view(s)</source>
        <translation><numerusform>Identità %1 assegnata in %n vista</numerusform><numerusform>Identità %1 assegnata in %n viste</numerusform></translation>
    </message>
    <message>
        <source>Added person %1 from the detection</source>
        <translation>Aggiunta la persona %1 dal rilevamento</translation>
    </message>
    <message>
        <source>Added person %1: mark their joints</source>
        <translation>Aggiunta la persona %1: segna le sue articolazioni</translation>
    </message>
    <message numerus="yes">
        <source>%1; %n left out for their warning</source>
        <translation><numerusform>%1; %n esclusa per il suo avviso</numerusform><numerusform>%1; %n escluse per il loro avviso</numerusform></translation>
    </message>
    <message>
        <source>Merging needs two people</source>
        <translation>Per unire servono due persone</translation>
    </message>
    <message>
        <source>Merge person</source>
        <translation>Unisci persona</translation>
    </message>
    <message>
        <source>Merge %1 into:</source>
        <translation>Unisci %1 a:</translation>
    </message>
    <message numerus="yes">
        <source>Merged %1 into %2 (%n view(s))</source>
        <translation><numerusform>%1 unita a %2 (%n vista)</numerusform><numerusform>%1 unita a %2 (%n viste)</numerusform></translation>
    </message>
    <message>
        <source>Remove person</source>
        <translation>Rimuovi persona</translation>
    </message>
    <message numerus="yes">
        <source>Remove %1 and their %n annotated view(s)? (Undo brings them back.)</source>
        <translation><numerusform>Rimuovere %1 e la sua %n vista annotata? (Annulla la riporta.)</numerusform><numerusform>Rimuovere %1 e le sue %n viste annotate? (Annulla le riporta.)</numerusform></translation>
    </message>
    <message>
        <source>Removed %1</source>
        <translation>Rimossa %1</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Giunto</translation>
    </message>
    <message numerus="yes">
        <source>Frame-set %1: %2/%3 views, %n person(s), %4/%5 joints</source>
        <translation><numerusform>Frame-set %1: %2/%3 viste, %n persona, %4/%5 articolazioni</numerusform><numerusform>Frame-set %1: %2/%3 viste, %n persone, %4/%5 articolazioni</numerusform></translation>
    </message>
    <message>
        <source> — complete</source>
        <translation> — completo</translation>
    </message>
    <message>
        <source>Nobody is listed yet: Add a person (P) to start</source>
        <translation>Nessuna persona ancora: Aggiungi una persona (P) per iniziare</translation>
    </message>
</context>
<context>
    <name>mvreid::AnnotationSession</name>
    <message>
        <source>frame-set %1</source>
        <translation>frame-set %1</translation>
    </message>
    <message>
        <source>person %1</source>
        <translation>persona %1</translation>
    </message>
    <message>
        <source>place %1</source>
        <translation>posiziona %1</translation>
    </message>
    <message>
        <source>move %1</source>
        <translation>sposta %1</translation>
    </message>
    <message>
        <source>clear %1</source>
        <translation>cancella %1</translation>
    </message>
    <message>
        <source>mark %1 occluded</source>
        <translation>segna %1 come occluso</translation>
    </message>
    <message>
        <source>mark %1 visible</source>
        <translation>segna %1 come visibile</translation>
    </message>
    <message>
        <source>swap left and right</source>
        <translation>scambia sinistra e destra</translation>
    </message>
    <message>
        <source>accept proposed %1</source>
        <translation>accetta %1 proposto</translation>
    </message>
    <message numerus="yes">
        <source>accept %n proposed joint(s)</source>
        <translation><numerusform>accetta %n articolazione proposta</numerusform><numerusform>accetta %n articolazioni proposte</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>accept %n proposed joint(s) in every view</source>
        <translation><numerusform>accetta %n articolazione proposta in ogni vista</numerusform><numerusform>accetta %n articolazioni proposte in ogni vista</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>copy %n joint(s) from frame-set %1</source>
        <translation><numerusform>copia %n articolazione dal frame-set %1</numerusform><numerusform>copia %n articolazioni dal frame-set %1</numerusform></translation>
    </message>
    <message>
        <source>give identity %1</source>
        <translation>dà l'identità %1</translation>
    </message>
    <message numerus="yes">
        <source>annotate %n joint(s) from a detection</source>
        <translation><numerusform>annota %n articolazione da un rilevamento</numerusform><numerusform>annota %n articolazioni da un rilevamento</numerusform></translation>
    </message>
    <message>
        <source>add person</source>
        <translation>aggiunge la persona</translation>
    </message>
    <message>
        <source>clear the name</source>
        <translation>cancella il nome</translation>
    </message>
    <message>
        <source>name "%1"</source>
        <translation>chiama "%1"</translation>
    </message>
    <message>
        <source>describe as "%1"</source>
        <translation>descrive come "%1"</translation>
    </message>
    <message>
        <source>new id %1</source>
        <translation>nuovo identificativo %1</translation>
    </message>
    <message numerus="yes">
        <source>merge into %1 (%n view(s))</source>
        <translation><numerusform>unisce a %1 (%n vista)</numerusform><numerusform>unisce a %1 (%n viste)</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>remove with %n annotated view(s)</source>
        <translation><numerusform>rimuove con %n vista annotata</numerusform><numerusform>rimuove con %n viste annotate</numerusform></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Open a dataset first</source>
        <translation>Apri prima un dataset</translation>
    </message>
    <message>
        <source>Add a person first (People: Add, or P)</source>
        <translation>Aggiungi prima una persona (Persone: Aggiungi, o P)</translation>
    </message>
    <message>
        <source>No such view</source>
        <translation>Vista inesistente</translation>
    </message>
    <message>
        <source>The image of %1 cannot be shown: nothing is placed there</source>
        <translation>L'immagine di %1 non può essere mostrata: lì non si posiziona nulla</translation>
    </message>
    <message>
        <source>Click outside the image of %1: nothing placed</source>
        <translation>Clic fuori dall'immagine di %1: nulla posizionato</translation>
    </message>
    <message>
        <source>Not marked in this view</source>
        <translation>Non segnato in questa vista</translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s) left out: their error is above the warning threshold (A accepts one)</source>
        <translation><numerusform>%n proposta esclusa: il suo errore supera la soglia di avviso (A ne accetta una)</numerusform><numerusform>%n proposte escluse: il loro errore supera la soglia di avviso (A ne accetta una)</numerusform></translation>
    </message>
    <message>
        <source>No proposal here</source>
        <translation>Nessuna proposta qui</translation>
    </message>
    <message>
        <source>Nothing to copy from the previous frame-set</source>
        <translation>Nulla da copiare dal frame-set precedente</translation>
    </message>
    <message>
        <source>Pick a detection first (Shift+click)</source>
        <translation>Scegli prima un rilevamento (Maiusc+clic)</translation>
    </message>
    <message>
        <source>%1 is already annotated in camera %2</source>
        <translation>%1 è già annotato nella telecamera %2</translation>
    </message>
    <message>
        <source>Nothing changed</source>
        <translation>Nulla è cambiato</translation>
    </message>
</context>
<context>
    <name>mvreid::CameraView</name>
    <message>
        <source>loading...</source>
        <translation>caricamento...</translation>
    </message>
    <message>
        <source>%1 (%2 px)</source>
        <translation>%1 (%2 px)</translation>
    </message>
    <message>
        <source>%1 (%2 px)!</source>
        <translation>%1 (%2 px)!</translation>
    </message>
    <message>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message>
        <source>%1 (no image)</source>
        <translation>%1 (nessuna immagine)</translation>
    </message>
    <message>
        <source>T%1 (filled)</source>
        <translation>T%1 (colmata)</translation>
    </message>
    <message>
        <source>T%1</source>
        <translation>T%1</translation>
    </message>
    <message>
        <source>fused joint: ● within %1 px of the annotation, ✕ beyond</source>
        <translation>giunto fuso: ● entro %1 px dall'annotazione, ✕ oltre</translation>
    </message>
</context>
<context>
    <name>mvreid::ChartView</name>
    <message>
        <source>Right click: enlarge, export PNG or SVG, export the data as CSV</source>
        <translation>Clic destro: ingrandisci, esporta PNG o SVG, esporta i dati come CSV</translation>
    </message>
    <message>
        <source>Enlarge in its own window</source>
        <translation>Ingrandisci in una finestra propria</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Esportazione non riuscita</translation>
    </message>
    <message>
        <source>Export PNG...</source>
        <translation>Esporta PNG...</translation>
    </message>
    <message>
        <source>Export chart as PNG</source>
        <translation>Esporta il grafico come PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Immagini PNG (*.png)</translation>
    </message>
    <message>
        <source>Export SVG...</source>
        <translation>Esporta SVG...</translation>
    </message>
    <message>
        <source>Export chart as SVG</source>
        <translation>Esporta il grafico come SVG</translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation>Disegni SVG (*.svg)</translation>
    </message>
    <message>
        <source>Export data (CSV)...</source>
        <translation>Esporta i dati (CSV)...</translation>
    </message>
    <message>
        <source>Export chart data as CSV</source>
        <translation>Esporta i dati del grafico come CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>File CSV (*.csv)</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>Grafico</translation>
    </message>
    <message>
        <source>%1: cannot encode the PNG</source>
        <translation>%1: impossibile codificare il PNG</translation>
    </message>
</context>
<context>
    <name>mvreid::FrameSetBrowser</name>
    <message>
        <source>Frame-set</source>
        <translation>Frame-set</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>fused</source>
        <translation>fuso</translation>
    </message>
    <message>
        <source>matched</source>
        <translation>confrontato</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Riproduci</translation>
    </message>
    <message>
        <source>Play / pause through the frame-sets (Space)</source>
        <translation>Riproduci / metti in pausa i frame-set (Spazio)</translation>
    </message>
    <message>
        <source> /s</source>
        <translation> /s</translation>
    </message>
    <message>
        <source>Frame-sets per second while playing</source>
        <translation>Frame-set al secondo durante la riproduzione</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Filter (index, state: annotated, partly annotated, fused, matched)</source>
        <translation>Filtro (indice, stato: annotato, annotato in parte, fuso, confrontato)</translation>
    </message>
    <message>
        <source>Incomplete only</source>
        <translation>Solo incompleti</translation>
    </message>
    <message>
        <source>Only the frame-sets where someone is not annotated in every view yet (N goes to the next one)</source>
        <translation>Solo i frame-set dove qualcuno non è ancora annotato in ogni vista (N va al successivo)</translation>
    </message>
    <message numerus="yes">
        <source>%1/%2 views, %n person(s), %3/%4 joints</source>
        <translation><numerusform>%1/%2 viste, %n persona, %3/%4 articolazioni</numerusform><numerusform>%1/%2 viste, %n persone, %3/%4 articolazioni</numerusform></translation>
    </message>
    <message>
        <source>annotated</source>
        <translation>annotato</translation>
    </message>
    <message>
        <source>partly annotated</source>
        <translation>annotato in parte</translation>
    </message>
</context>
<context>
    <name>mvreid::FrameSetImages</name>
    <message>
        <source>image missing: %1</source>
        <translation>immagine mancante: %1</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>impossibile leggere %1</translation>
    </message>
    <message>
        <source>Cannot show an image: %1</source>
        <translation>Impossibile mostrare un'immagine: %1</translation>
    </message>
</context>
<context>
    <name>mvreid::FusionPanel</name>
    <message>
        <source>Run on selected frame-sets</source>
        <translation>Esegui sui frame-set selezionati</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>Frame-set</source>
        <translation>Frame-set</translation>
    </message>
    <message numerus="yes">
        <source>Running on %n frame-set(s)...</source>
        <translation><numerusform>Esecuzione su %n frame-set...</numerusform><numerusform>Esecuzione su %n frame-set...</numerusform></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Non riuscito: %1</translation>
    </message>
    <message>
        <source>Error (px)</source>
        <translation>Errore (px)</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>simulato</translation>
    </message>
    <message>
        <source>PBD</source>
        <translation>PBD</translation>
    </message>
    <message>
        <source>Best detection, %1 (px)</source>
        <translation>Miglior rilevamento, %1 (px)</translation>
    </message>
    <message>
        <source>Fuse the frame-sets selected in the Frame-sets list (Ctrl+R)</source>
        <translation>Fonde i frame-set selezionati nell'elenco dei frame-set (Ctrl+R)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <source>Show or hide the method and detector settings</source>
        <translation>Mostra o nasconde le impostazioni del metodo e del rilevatore</translation>
    </message>
    <message>
        <source>the dataset's runs/ folder</source>
        <translation>la cartella runs/ del dataset</translation>
    </message>
    <message>
        <source>Every run is saved here as it goes (a results file per run)</source>
        <translation>Ogni esecuzione è salvata qui mentre procede (un file di risultati per esecuzione)</translation>
    </message>
    <message>
        <source>Choose...</source>
        <translation>Scegli...</translation>
    </message>
    <message>
        <source>Save runs in</source>
        <translation>Salva le esecuzioni in</translation>
    </message>
    <message>
        <source>Cannot save runs in %1: %2</source>
        <translation>Impossibile salvare le esecuzioni in %1: %2</translation>
    </message>
    <message>
        <source>no run</source>
        <translation>nessuna esecuzione</translation>
    </message>
    <message>
        <source>Cancelled before the first frame-set; still showing %1.</source>
        <translation>Annullata prima del primo frame-set; si mostra ancora %1.</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 frame-sets: kept as an incomplete run in the Runs list; still showing %3.</source>
        <translation>Annullata dopo %1 di %2 frame-set: tenuta come esecuzione incompleta nell'elenco delle esecuzioni; si mostra ancora %3.</translation>
    </message>
    <message>
        <source>No fusion run yet: choose the method and the detector, select frame-sets and run (or File &gt; Open results).</source>
        <translation>Ancora nessuna fusione: scegli il metodo e il rilevatore, seleziona i frame-set ed esegui (oppure File &gt; Apri risultati).</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;%2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;%2</translation>
    </message>
    <message>
        <source> (incomplete: stopped before the end)</source>
        <translation> (incompleta: fermata prima della fine)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame-set(s)</source>
        <translation><numerusform>%n frame-set</numerusform><numerusform>%n frame-set</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%n people</source>
        <translation><numerusform>%n persona</numerusform><numerusform>%n persone</numerusform></translation>
    </message>
    <message>
        <source>; mean reprojection error %1 px</source>
        <translation>; errore medio di riproiezione %1 px</translation>
    </message>
    <message numerus="yes">
        <source>Floor under %n ankle(s); statures %1 / %2 / %3 m (min / median / max)</source>
        <translation><numerusform>Pavimento sotto %n caviglia; stature %1 / %2 / %3 m (min / mediana / max)</numerusform><numerusform>Pavimento sotto %n caviglie; stature %1 / %2 / %3 m (min / mediana / max)</numerusform></translation>
    </message>
    <message>
        <source>; everybody stands on it</source>
        <translation>; tutti vi stanno in piedi</translation>
    </message>
    <message>
        <source>frame-set %1 person %2</source>
        <translation>frame-set %1 persona %2</translation>
    </message>
    <message numerus="yes">
        <source>; %n implausible (not standing on it): %1</source>
        <translation><numerusform>; %n non plausibile (non vi sta in piedi): %1</numerusform><numerusform>; %n non plausibili (non vi stanno in piedi): %1</numerusform></translation>
    </message>
    <message>
        <source>No floor found under the people (too few ankles)</source>
        <translation>Nessun pavimento trovato sotto le persone (troppe poche caviglie)</translation>
    </message>
    <message numerus="yes">
        <source>Against the annotations (%n picture(s)): mean pose error single camera %1 px, fused %2 px</source>
        <translation><numerusform>Rispetto alle annotazioni (%n immagine): errore medio di posa telecamera singola %1 px, fuso %2 px</numerusform><numerusform>Rispetto alle annotazioni (%n immagini): errore medio di posa telecamera singola %1 px, fuso %2 px</numerusform></translation>
    </message>
    <message>
        <source>No annotated person matches a fused one: no pose error to show.</source>
        <translation>Nessuna persona annotata corrisponde a una fusa: nessun errore di posa da mostrare.</translation>
    </message>
    <message>
        <source>People</source>
        <translation>Persone</translation>
    </message>
    <message>
        <source>Reprojection (px)</source>
        <translation>Riproiezione (px)</translation>
    </message>
    <message>
        <source>Implausible</source>
        <translation>Non plausibili</translation>
    </message>
    <message>
        <source>Fused, %1 (px)</source>
        <translation>Fuso, %1 (px)</translation>
    </message>
    <message>
        <source> (pictures)</source>
        <translation> (immagini)</translation>
    </message>
    <message>
        <source>Pose error per picture (eq. 4.1), %1 detector</source>
        <translation>Errore di posa per immagine (eq. 4.1), rilevatore %1</translation>
    </message>
    <message>
        <source>single camera</source>
        <translation>telecamera singola</translation>
    </message>
    <message>
        <source>reprojection</source>
        <translation>riproiezione</translation>
    </message>
    <message>
        <source>Reprojection error per person</source>
        <translation>Errore di riproiezione per persona</translation>
    </message>
    <message>
        <source>Mean error (px)</source>
        <translation>Errore medio (px)</translation>
    </message>
    <message>
        <source>person %1</source>
        <translation>persona %1</translation>
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation>Impossibile eseguire: %1</translation>
    </message>
</context>
<context>
    <name>mvreid::FusionRuns</name>
    <message>
        <source>Open a dataset before its results</source>
        <translation>Apri un dataset prima dei suoi risultati</translation>
    </message>
    <message>
        <source>No run to save</source>
        <translation>Nessuna esecuzione da salvare</translation>
    </message>
</context>
<context>
    <name>mvreid::HelpMenu</name>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Scorciatoie da tastiera</translation>
    </message>
    <message>
        <source>&amp;About mvreid studio</source>
        <translation>&amp;Informazioni su mvreid studio</translation>
    </message>
    <message>
        <source>About mvreid studio</source>
        <translation>Informazioni su mvreid studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;mvreid studio %1&lt;/b&gt;&lt;br&gt;People re-identification in calibrated multi-camera networks.&lt;br&gt;&lt;br&gt;Qt %2&lt;br&gt;VTK %3&lt;br&gt;PCL %4&lt;br&gt;OpenCV %5</source>
        <translation>&lt;b&gt;mvreid studio %1&lt;/b&gt;&lt;br&gt;Re-identificazione di persone in reti di telecamere calibrate.&lt;br&gt;&lt;br&gt;Qt %2&lt;br&gt;VTK %3&lt;br&gt;PCL %4&lt;br&gt;OpenCV %5</translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Down, Right&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Up, Left&lt;/b&gt;&lt;/td&gt;&lt;td&gt;previous frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next incomplete frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;P&lt;/b&gt;&lt;/td&gt;&lt;td&gt;add a person (from the picked detection, if any)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;place the armed joint (on the image only)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;move a joint (kept on the image)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td colspan=2&gt;Keys act on the view under the mouse and on the joint under it, else the armed one:&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Delete&lt;/b&gt;&lt;/td&gt;&lt;td&gt;clear the joint&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;V&lt;/b&gt;&lt;/td&gt;&lt;td&gt;toggle visible/occluded&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;swap left and right&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the proposal (under the mouse, else the armed joint's)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the person's proposals in this view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Shift+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the person's proposals in every view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+C&lt;/b&gt;&lt;/td&gt;&lt;td&gt;copy the previous frame-set's joints where they are missing&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;I&lt;/b&gt;&lt;/td&gt;&lt;td&gt;assign the chosen identity to the current annotation&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Shift+click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pick a detection (then I makes it an annotation)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Z; Ctrl+Y, Ctrl+Shift+Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;undo; redo (both go to where the edit was made)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;J&lt;/b&gt;&lt;/td&gt;&lt;td&gt;joint initials always shown&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Wheel, right drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom, pan a view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F&lt;/b&gt;&lt;/td&gt;&lt;td&gt;fit the views&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Double click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;enlarge a view / back to the grid (places nothing)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;reset the 3D view&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Pag Giù, Destra&lt;/b&gt;&lt;/td&gt;&lt;td&gt;frame-set successivo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Pag Su, Sinistra&lt;/b&gt;&lt;/td&gt;&lt;td&gt;frame-set precedente&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N&lt;/b&gt;&lt;/td&gt;&lt;td&gt;frame-set incompleto successivo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;P&lt;/b&gt;&lt;/td&gt;&lt;td&gt;aggiunge una persona (dal rilevamento scelto, se c'è)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Clic&lt;/b&gt;&lt;/td&gt;&lt;td&gt;posiziona il giunto armato (solo sull'immagine)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Trascinamento&lt;/b&gt;&lt;/td&gt;&lt;td&gt;sposta un giunto (tenuto sull'immagine)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td colspan=2&gt;I tasti agiscono sulla vista sotto il mouse e sul giunto sotto di esso, altrimenti su quello armato:&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Canc&lt;/b&gt;&lt;/td&gt;&lt;td&gt;cancella il giunto&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;V&lt;/b&gt;&lt;/td&gt;&lt;td&gt;alterna visibile/occluso&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;scambia sinistra e destra&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accetta la proposta (sotto il mouse, altrimenti quella del giunto armato)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accetta le proposte della persona in questa vista&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Maiusc+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accetta le proposte della persona in ogni vista&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Maiusc+C&lt;/b&gt;&lt;/td&gt;&lt;td&gt;copia i giunti del frame-set precedente dove mancano&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;I&lt;/b&gt;&lt;/td&gt;&lt;td&gt;assegna l'identità scelta all'annotazione corrente&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Maiusc+clic&lt;/b&gt;&lt;/td&gt;&lt;td&gt;sceglie un rilevamento (poi I ne fa un'annotazione)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Z; Ctrl+Y, Ctrl+Maiusc+Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;annulla; ripeti (entrambi vanno dove la modifica è stata fatta)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;J&lt;/b&gt;&lt;/td&gt;&lt;td&gt;iniziali dei giunti sempre visibili&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Rotella, trascinamento destro&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom, spostamento di una vista&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F&lt;/b&gt;&lt;/td&gt;&lt;td&gt;adatta le viste&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Doppio clic&lt;/b&gt;&lt;/td&gt;&lt;td&gt;ingrandisce una vista / torna alla griglia (non posiziona nulla)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;ripristina la vista 3D&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;maximise the current view / back to the grid&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F11&lt;/b&gt;&lt;/td&gt;&lt;td&gt;the views only / back to the panels&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Space&lt;/b&gt;&lt;/td&gt;&lt;td&gt;play / pause the frame-sets&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;open fusion results&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;massimizza la vista corrente / torna alla griglia&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F11&lt;/b&gt;&lt;/td&gt;&lt;td&gt;solo le viste / torna ai pannelli&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Spazio&lt;/b&gt;&lt;/td&gt;&lt;td&gt;riproduci / metti in pausa i frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Maiusc+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;apre i risultati della fusione&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Scorciatoie da tastiera</translation>
    </message>
</context>
<context>
    <name>mvreid::MainWindow</name>
    <message>
        <source>mvreid studio</source>
        <translation>mvreid studio</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Salvato %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Salvataggio automatico non riuscito: %1</translation>
    </message>
    <message>
        <source>Frame-sets</source>
        <translation>Frame-set</translation>
    </message>
    <message>
        <source>3D scene</source>
        <translation>Scena 3D</translation>
    </message>
    <message>
        <source>Annotation</source>
        <translation>Annotazione</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Cronologia</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Open dataset...</source>
        <translation>&amp;Apri dataset...</translation>
    </message>
    <message>
        <source>Open dataset folder</source>
        <translation>Apri la cartella del dataset</translation>
    </message>
    <message>
        <source>Cannot open dataset</source>
        <translation>Impossibile aprire il dataset</translation>
    </message>
    <message>
        <source>Open &amp;calibration...</source>
        <translation>Apri &amp;calibrazione...</translation>
    </message>
    <message>
        <source>Open calibration</source>
        <translation>Apri calibrazione</translation>
    </message>
    <message>
        <source>Calibrations (*.json *.yaml *.yml *.txt);;All files (*)</source>
        <translation>Calibrazioni (*.json *.yaml *.yml *.txt);;Tutti i file (*)</translation>
    </message>
    <message>
        <source>Cannot open calibration</source>
        <translation>Impossibile aprire la calibrazione</translation>
    </message>
    <message>
        <source>Recent datasets</source>
        <translation>Dataset recenti</translation>
    </message>
    <message>
        <source>&amp;Save annotations</source>
        <translation>&amp;Salva annotazioni</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Modifica</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visualizza</translation>
    </message>
    <message>
        <source>Best detection (PBD)</source>
        <translation>Migliore rilevamento (PBD)</translation>
    </message>
    <message>
        <source>Fused skeleton</source>
        <translation>Scheletro fuso</translation>
    </message>
    <message>
        <source>All candidates</source>
        <translation>Tutti i candidati</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Verità di riferimento</translation>
    </message>
    <message>
        <source>&amp;Fit views</source>
        <translation>&amp;Adatta le viste</translation>
    </message>
    <message>
        <source>&amp;Reset 3D view</source>
        <translation>&amp;Ripristina la vista 3D</translation>
    </message>
    <message>
        <source>&amp;Next frame-set</source>
        <translation>Frame-set &amp;successivo</translation>
    </message>
    <message>
        <source>&amp;Previous frame-set</source>
        <translation>Frame-set &amp;precedente</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Esegui</translation>
    </message>
    <message>
        <source>%1 - mvreid studio</source>
        <translation>%1 - mvreid studio</translation>
    </message>
    <message>
        <source>Opened calibration %1</source>
        <translation>Aperta la calibrazione %1</translation>
    </message>
    <message>
        <source>Opened dataset %1</source>
        <translation>Aperto il dataset %1</translation>
    </message>
    <message>
        <source>No demo dataset in %1 and no Panoptic demo calibration at %2</source>
        <translation>Nessun dataset demo in %1 e nessuna calibrazione demo Panoptic in %2</translation>
    </message>
    <message>
        <source>Frame-set %1</source>
        <translation>Frame-set %1</translation>
    </message>
    <message>
        <source>No frame-set</source>
        <translation>Nessun frame-set</translation>
    </message>
    <message>
        <source>Camera %1</source>
        <translation>Telecamera %1</translation>
    </message>
    <message>
        <source>Mark %1 of %2</source>
        <translation>Segna %1 di %2</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <source>Fusion</source>
        <translation>Fusione</translation>
    </message>
    <message>
        <source>&amp;Fusion on selected frame-sets</source>
        <translation>&amp;Fusione sui frame-set selezionati</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>Confronto</translation>
    </message>
    <message>
        <source>&amp;Matching</source>
        <translation>&amp;Confronto</translation>
    </message>
    <message>
        <source>Saved the run in %1</source>
        <translation>Esecuzione salvata in %1</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Esecuzioni</translation>
    </message>
    <message>
        <source>Compare runs</source>
        <translation>Confronta esecuzioni</translation>
    </message>
    <message>
        <source>Opened results %1</source>
        <translation>Aperti i risultati %1</translation>
    </message>
    <message>
        <source>Open &amp;results...</source>
        <translation>Apri &amp;risultati...</translation>
    </message>
    <message>
        <source>Open results</source>
        <translation>Apri risultati</translation>
    </message>
    <message>
        <source>Open the dataset the results belong to first.</source>
        <translation>Apri prima il dataset a cui appartengono i risultati.</translation>
    </message>
    <message>
        <source>Open fusion results</source>
        <translation>Apri i risultati della fusione</translation>
    </message>
    <message>
        <source>Fusion results (*.json);;All files (*)</source>
        <translation>Risultati della fusione (*.json);;Tutti i file (*)</translation>
    </message>
    <message>
        <source>Cannot open results</source>
        <translation>Impossibile aprire i risultati</translation>
    </message>
    <message>
        <source>Save results &amp;as...</source>
        <translation>Salva i risultati &amp;come...</translation>
    </message>
    <message>
        <source>No fusion run to save</source>
        <translation>Nessuna fusione da salvare</translation>
    </message>
    <message>
        <source>Save fusion results</source>
        <translation>Salva i risultati della fusione</translation>
    </message>
    <message>
        <source>Fusion results (*.json)</source>
        <translation>Risultati della fusione (*.json)</translation>
    </message>
    <message>
        <source>Cannot save results</source>
        <translation>Impossibile salvare i risultati</translation>
    </message>
    <message>
        <source>&amp;Play / pause</source>
        <translation>&amp;Riproduci / pausa</translation>
    </message>
    <message>
        <source>Ma&amp;ximise the current view</source>
        <translation>Ma&amp;ssimizza la vista corrente</translation>
    </message>
    <message>
        <source>&amp;Views only</source>
        <translation>Solo le &amp;viste</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>Ripristina la &amp;disposizione</translation>
    </message>
    <message>
        <source>Next &amp;incomplete frame-set</source>
        <translation>Frame-set &amp;incompleto successivo</translation>
    </message>
    <message>
        <source>Every other frame-set is complete</source>
        <translation>Ogni altro frame-set è completo</translation>
    </message>
    <message>
        <source>Joint &amp;initials</source>
        <translation>&amp;Iniziali delle articolazioni</translation>
    </message>
    <message>
        <source>Write each annotated joint's initials beside it (always shown under the mouse)</source>
        <translation>Scrive le iniziali di ogni articolazione annotata accanto a essa (sotto il mouse sempre)</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) missing, first: %1</source>
        <translation><numerusform>%n immagine mancante: %1</numerusform><numerusform>%n immagini mancanti, la prima: %1</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>skipped %n run file(s): %1</source>
        <translation><numerusform>saltato %n file di esecuzione: %1</numerusform><numerusform>saltati %n file di esecuzione: %1</numerusform></translation>
    </message>
    <message>
        <source>Opened dataset %1; %2</source>
        <translation>Aperto il dataset %1; %2</translation>
    </message>
    <message>
        <source>Add a person to annotate (P)</source>
        <translation>Aggiungi una persona da annotare (P)</translation>
    </message>
</context>
<context>
    <name>mvreid::MatchingPanel</name>
    <message>
        <source>Descriptor default</source>
        <translation>Predefinita del descrittore</translation>
    </message>
    <message>
        <source>Skeleton parts matching (SPM)</source>
        <translation>Confronto per parti dello scheletro (SPM)</translation>
    </message>
    <message>
        <source>Full skeleton matching (FSM)</source>
        <translation>Confronto dello scheletro intero (FSM)</translation>
    </message>
    <message>
        <source>FSM, same camera</source>
        <translation>FSM, stessa telecamera</translation>
    </message>
    <message>
        <source>Annotated skeletons</source>
        <translation>Scheletri annotati</translation>
    </message>
    <message>
        <source>Descriptors</source>
        <translation>Descrittori</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Distanza</translation>
    </message>
    <message>
        <source>Strategy</source>
        <translation>Strategia</translation>
    </message>
    <message>
        <source>Skeletons</source>
        <translation>Scheletri</translation>
    </message>
    <message>
        <source>Gallery</source>
        <translation>Galleria</translation>
    </message>
    <message>
        <source>Theta</source>
        <translation>Theta</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>Testa</translation>
    </message>
    <message>
        <source>Upper torso</source>
        <translation>Busto superiore</translation>
    </message>
    <message>
        <source>Arms</source>
        <translation>Braccia</translation>
    </message>
    <message>
        <source>Hands</source>
        <translation>Mani</translation>
    </message>
    <message>
        <source>Lower torso</source>
        <translation>Busto inferiore</translation>
    </message>
    <message>
        <source>Legs</source>
        <translation>Gambe</translation>
    </message>
    <message>
        <source>Feet</source>
        <translation>Piedi</translation>
    </message>
    <message>
        <source>From detection rates</source>
        <translation>Dai tassi di rilevamento</translation>
    </message>
    <message>
        <source>Run matching</source>
        <translation>Esegui il confronto</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Metodo</translation>
    </message>
    <message>
        <source>Rank-1 (%)</source>
        <translation>Rango 1 (%)</translation>
    </message>
    <message>
        <source>nAUC (%)</source>
        <translation>nAUC (%)</translation>
    </message>
    <message>
        <source>mAP (%)</source>
        <translation>mAP (%)</translation>
    </message>
    <message>
        <source>Queries</source>
        <translation>Interrogazioni</translation>
    </message>
    <message>
        <source>Choose at least one descriptor.</source>
        <translation>Scegli almeno un descrittore.</translation>
    </message>
    <message>
        <source>Matching...</source>
        <translation>Confronto in corso...</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Non riuscito: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n method(s) evaluated</source>
        <translation><numerusform>%n metodo valutato</numerusform><numerusform>%n metodi valutati</numerusform></translation>
    </message>
    <message>
        <source>Cumulative matching characteristic</source>
        <translation>Caratteristica cumulativa di corrispondenza (CMC)</translation>
    </message>
    <message>
        <source>Rank</source>
        <translation>Rango</translation>
    </message>
    <message>
        <source>Recognition rate (%)</source>
        <translation>Tasso di riconoscimento (%)</translation>
    </message>
    <message>
        <source>Frame-set</source>
        <translation>Frame-set</translation>
    </message>
    <message>
        <source>Person</source>
        <translation>Persona</translation>
    </message>
    <message>
        <source>#%1</source>
        <translation>#%1</translation>
    </message>
    <message>
        <source>absent</source>
        <translation>assente</translation>
    </message>
    <message>
        <source>Per person...</source>
        <translation>Per persona...</translation>
    </message>
    <message>
        <source>Pick the model frame-sets of each person</source>
        <translation>Scegli i frame-set modello di ogni persona</translation>
    </message>
    <message>
        <source>Checked: that frame-set supplies the person's gallery model</source>
        <translation>Selezionato: quel frame-set fornisce il modello della persona nella galleria</translation>
    </message>
    <message>
        <source>Query %1 in frame-set %2: rank %3</source>
        <translation>Interrogazione %1 nel frame-set %2: rango %3</translation>
    </message>
    <message>
        <source>Query %1 in frame-set %2: not in the gallery</source>
        <translation>Interrogazione %1 nel frame-set %2: assente dalla galleria</translation>
    </message>
    <message>
        <source>The skeletons whose joints the descriptors are taken at: the annotated ones or a fusion run's</source>
        <translation>Gli scheletri ai cui giunti si calcolano i descrittori: quelli annotati o quelli di una fusione</translation>
    </message>
    <message>
        <source>Theta = the chosen run's detection rate per joint group against the annotations (Table 4.1)</source>
        <translation>Theta = il tasso di rilevamento per gruppo di giunti dell'esecuzione scelta rispetto alle annotazioni (Tabella 4.1)</translation>
    </message>
    <message>
        <source>No annotated person matches that run's people: no detection rates.</source>
        <translation>Nessuna persona annotata corrisponde alle persone di quell'esecuzione: nessun tasso di rilevamento.</translation>
    </message>
    <message>
        <source>Fused: %1</source>
        <translation>Fusi: %1</translation>
    </message>
    <message>
        <source>Gallery frame-sets, e.g. 0 or 0-2,5, per person p1=0;p2=3, or leave-one-out</source>
        <translation>Frame-set della galleria, ad es. 0 oppure 0-2,5, per persona p1=0;p2=3, o leave-one-out</translation>
    </message>
    <message>
        <source>Leave one out</source>
        <translation>Uno escluso</translation>
    </message>
    <message>
        <source>Each frame-set in turn gives the queries, all the others the gallery</source>
        <translation>Ogni frame-set a turno fornisce le interrogazioni, tutti gli altri la galleria</translation>
    </message>
    <message>
        <source>Patches from the person</source>
        <translation>Zone prese dalla persona</translation>
    </message>
    <message>
        <source>Each joint's part of the 3D body, on the foreground against the median background; joints hidden by others left out</source>
        <translation>La parte del corpo 3D di ogni articolazione, sul primo piano rispetto allo sfondo mediano; articolazioni nascoste da altri escluse</translation>
    </message>
    <message>
        <source>Matching: %1 (%2/%3)</source>
        <translation>Confronto: %1 (%2/%3)</translation>
    </message>
    <message>
        <source>Sampling options</source>
        <translation>Opzioni di campionamento</translation>
    </message>
</context>
<context>
    <name>mvreid::OptionForm</name>
    <message>
        <source>Browse...</source>
        <translation>Sfoglia...</translation>
    </message>
</context>
<context>
    <name>mvreid::RankingBrowser</name>
    <message>
        <source>Select a query to see its ranking.</source>
        <translation>Seleziona un'interrogazione per vederne la classifica.</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;th&gt;Joint&lt;/th&gt;&lt;th&gt;distance&lt;/th&gt;&lt;th&gt;share&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;th&gt;Giunto&lt;/th&gt;&lt;th&gt;distanza&lt;/th&gt;&lt;th&gt;quota&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
</context>
<context>
    <name>mvreid::RunComparisonPanel</name>
    <message>
        <source>Swap A and B</source>
        <translation>Scambia A e B</translation>
    </message>
    <message>
        <source>CSV...</source>
        <translation>CSV...</translation>
    </message>
    <message>
        <source>Export the table as CSV</source>
        <translation>Esporta la tabella come CSV</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Per frame-set</source>
        <translation>Per frame-set</translation>
    </message>
    <message>
        <source>Per picture (Figs. 4.3/4.4)</source>
        <translation>Per immagine (Figg. 4.3/4.4)</translation>
    </message>
    <message>
        <source>Export the comparison as CSV</source>
        <translation>Esporta il confronto come CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>File CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Esportazione non riuscita</translation>
    </message>
    <message>
        <source>Two runs are needed: run fusion twice (e.g. best detections and MRE) or open results files, then choose A and B.</source>
        <translation>Servono due esecuzioni: esegui la fusione due volte (per esempio migliori rilevamenti e MRE) o apri file di risultati, poi scegli A e B.</translation>
    </message>
    <message>
        <source>Choose the runs A and B.</source>
        <translation>Scegli le esecuzioni A e B.</translation>
    </message>
    <message>
        <source>A: %1&lt;br&gt;B: %2</source>
        <translation>A: %1&lt;br&gt;B: %2</translation>
    </message>
    <message>
        <source>Mean reprojection error A %1 px, B %2 px; %3 of A's %4 people found by B too, %5 m apart on average</source>
        <translation>Errore medio di riproiezione A %1 px, B %2 px; %3 delle %4 persone di A trovate anche da B, in media a %5 m</translation>
    </message>
    <message>
        <source>Mean pose error against the annotations: A %1 px, B %2 px (B - A %3 px)</source>
        <translation>Errore medio di posa rispetto alle annotazioni: A %1 px, B %2 px (B - A %3 px)</translation>
    </message>
    <message>
        <source>No annotations match these people: pose errors need ground truth.</source>
        <translation>Nessuna annotazione corrisponde a queste persone: gli errori di posa richiedono la verità di riferimento.</translation>
    </message>
    <message>
        <source>Frame-set</source>
        <translation>Frame-set</translation>
    </message>
    <message>
        <source>People A</source>
        <translation>Persone A</translation>
    </message>
    <message>
        <source>People B</source>
        <translation>Persone B</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>Entrambe</translation>
    </message>
    <message>
        <source>Apart (m)</source>
        <translation>Distanza (m)</translation>
    </message>
    <message>
        <source>Reproj. A (px)</source>
        <translation>Riproiez. A (px)</translation>
    </message>
    <message>
        <source>Reproj. B (px)</source>
        <translation>Riproiez. B (px)</translation>
    </message>
    <message>
        <source>Single camera (px)</source>
        <translation>Telecamera singola (px)</translation>
    </message>
    <message>
        <source>Pose A (px)</source>
        <translation>Posa A (px)</translation>
    </message>
    <message>
        <source>Pose B (px)</source>
        <translation>Posa B (px)</translation>
    </message>
    <message>
        <source>B - A (px)</source>
        <translation>B - A (px)</translation>
    </message>
    <message>
        <source>Mean pose error per frame-set (eq. 4.1)</source>
        <translation>Errore medio di posa per frame-set (eq. 4.1)</translation>
    </message>
    <message>
        <source>Error (px)</source>
        <translation>Errore (px)</translation>
    </message>
    <message>
        <source>Single camera</source>
        <translation>Telecamera singola</translation>
    </message>
    <message>
        <source>A: %1</source>
        <translation>A: %1</translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation>B: %1</translation>
    </message>
    <message>
        <source>Mean reprojection error per frame-set</source>
        <translation>Errore medio di riproiezione per frame-set</translation>
    </message>
    <message>
        <source>Pose error per picture (Figs. 4.3/4.4)</source>
        <translation>Errore di posa per immagine (Figg. 4.3/4.4)</translation>
    </message>
    <message>
        <source>Picture</source>
        <translation>Immagine</translation>
    </message>
    <message>
        <source>MRE reprojection error</source>
        <translation>Errore di riproiezione MRE</translation>
    </message>
    <message>
        <source>Nothing to export: choose two runs</source>
        <translation>Niente da esportare: scegli due esecuzioni</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: impossibile scrivere (%2)</translation>
    </message>
</context>
<context>
    <name>mvreid::RunsPanel</name>
    <message>
        <source>Open...</source>
        <translation>Apri...</translation>
    </message>
    <message>
        <source>Open a results file of mvreid fuse or of an earlier session (Ctrl+Shift+O)</source>
        <translation>Apre un file di risultati di mvreid fuse o di una sessione precedente (Ctrl+Maiusc+O)</translation>
    </message>
    <message>
        <source>Save as...</source>
        <translation>Salva come...</translation>
    </message>
    <message>
        <source>Save the current run to another file</source>
        <translation>Salva l'esecuzione corrente in un altro file</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Confronta</translation>
    </message>
    <message>
        <source>Compare the two selected runs (or the current one with the one before) frame-set by frame-set</source>
        <translation>Confronta le due esecuzioni selezionate (o la corrente con la precedente) frame-set per frame-set</translation>
    </message>
    <message>
        <source>Forget</source>
        <translation>Dimentica</translation>
    </message>
    <message>
        <source>Remove the selected run from the list (its file stays)</source>
        <translation>Toglie l'esecuzione selezionata dall'elenco (il suo file resta)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Esecuzione</translation>
    </message>
    <message>
        <source>Frame-sets</source>
        <translation>Frame-set</translation>
    </message>
    <message>
        <source>People</source>
        <translation>Persone</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annullata</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>completa</translation>
    </message>
    <message>
        <source>incomplete</source>
        <translation>incompleta</translation>
    </message>
</context>
<context>
    <name>options</name>
    <message>
        <source>Detector</source>
        <translation>Rilevatore</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>Rumore</translation>
    </message>
    <message>
        <source>Pixel noise (standard deviation)</source>
        <translation>Rumore in pixel (deviazione standard)</translation>
    </message>
    <message>
        <source>Left/right swaps</source>
        <translation>Scambi sinistra/destra</translation>
    </message>
    <message>
        <source>Left/right swap probability</source>
        <translation>Probabilità di scambio sinistra/destra</translation>
    </message>
    <message>
        <source>Outliers</source>
        <translation>Valori anomali</translation>
    </message>
    <message>
        <source>Outlier probability per joint</source>
        <translation>Probabilità di valore anomalo per articolazione</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seme</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Seme casuale</translation>
    </message>
    <message>
        <source>Fusion</source>
        <translation>Fusione</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Metodo</translation>
    </message>
    <message>
        <source>How each person's views are fused (§2.3)</source>
        <translation>Come si fondono le viste di ogni persona (§2.3)</translation>
    </message>
    <message>
        <source>Best detections</source>
        <translation>Migliori rilevamenti</translation>
    </message>
    <message>
        <source>Parts-cluster centroids</source>
        <translation>Centroidi dei gruppi di parti</translation>
    </message>
    <message>
        <source>Minimum reprojection error (MRE)</source>
        <translation>Minimo errore di riproiezione (MRE)</translation>
    </message>
    <message>
        <source>Flip-aware</source>
        <translation>Con scambio sinistra/destra</translation>
    </message>
    <message>
        <source>Also try every candidate with left and right exchanged</source>
        <translation>Prova anche ogni candidato con sinistra e destra scambiate</translation>
    </message>
    <message>
        <source>Robust views</source>
        <translation>Viste robuste</translation>
    </message>
    <message>
        <source>Drop a view whose error dominates (3 or more views)</source>
        <translation>Scarta una vista il cui errore domina (3 o più viste)</translation>
    </message>
    <message>
        <source>Fuse on the floor</source>
        <translation>Fondi sul pavimento</translation>
    </message>
    <message>
        <source>Fuse twice: find the floor under the people of the first fusion, then fuse every frame-set again on it (legs that do not reach it left out, people who do not stand on it refused)</source>
        <translation>Fonde due volte: trova il pavimento sotto le persone della prima fusione, poi fonde di nuovo ogni frame-set su di esso (le gambe che non lo raggiungono sono escluse, le persone che non vi stanno sopra rifiutate)</translation>
    </message>
    <message>
        <source>Robust joints</source>
        <translation>Giunti robusti</translation>
    </message>
    <message>
        <source>Per joint seen in 3 or more views, leave out the view that dominates its error (e.g. an ankle put on the knee of a person whose legs leave the image)</source>
        <translation>Per ogni articolazione vista in 3 o più viste, esclude la vista che ne domina l'errore (per esempio una caviglia messa sul ginocchio di una persona le cui gambe escono dall'immagine)</translation>
    </message>
    <message>
        <source>Candidates per view (k)</source>
        <translation>Candidati per vista (k)</translation>
    </message>
    <message>
        <source>Candidates per person and view</source>
        <translation>Candidati per persona e vista</translation>
    </message>
    <message>
        <source>World up</source>
        <translation>Alto del mondo</translation>
    </message>
    <message>
        <source>The calibration world's up axis (e.g. -y for CMU Panoptic, z for Pose2Sim): the floor is levelled along it</source>
        <translation>L'asse verticale del mondo della calibrazione (per esempio -y per CMU Panoptic, z per Pose2Sim): il pavimento resta orizzontale rispetto a esso</translation>
    </message>
    <message>
        <source>from the people</source>
        <translation>dalle persone</translation>
    </message>
    <message>
        <source>Minimum views</source>
        <translation>Viste minime</translation>
    </message>
    <message>
        <source>Views a person must be seen in (0: 3 on rigs of 4 or more cameras, else 2)</source>
        <translation>Viste in cui una persona deve essere vista (0: 3 con 4 o più telecamere, altrimenti 2)</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatico</translation>
    </message>
    <message>
        <source>Two-view people behind others</source>
        <translation>Persone di due viste dietro altre</translation>
    </message>
    <message>
        <source>With a floor and 3 or more views asked for: also people seen in 2 views whom every other view that could see them explains (a free candidate on them, or a nearer person over them)</source>
        <translation>Con un pavimento e 3 o più viste richieste: anche le persone viste in 2 viste che ogni altra vista che potrebbe vederle spiega (un candidato libero su di loro, o una persona più vicina davanti)</translation>
    </message>
    <message>
        <source>MRE search</source>
        <translation>Ricerca MRE</translation>
    </message>
    <message>
        <source>exact: branch and bound, proven minimal; fast: polynomial in views and candidates, proven minimal when a short exact check closes the gap; auto: exact on small search spaces, fast beyond</source>
        <translation>esatta: branch and bound, minimo dimostrato; veloce: polinomiale in viste e candidati, minimo dimostrato quando una breve verifica esatta chiude il divario; automatica: esatta su spazi di ricerca piccoli, veloce oltre</translation>
    </message>
    <message>
        <source>Auto (exact on small spaces)</source>
        <translation>Automatica (esatta sugli spazi piccoli)</translation>
    </message>
    <message>
        <source>Exact</source>
        <translation>Esatta</translation>
    </message>
    <message>
        <source>Fast (large rigs)</source>
        <translation>Veloce (molte telecamere)</translation>
    </message>
    <message>
        <source>Where each view's 2D candidates come from: the parts-based detector, a simulation from the annotations, or detections of other tools (see `mvreid import detections`)</source>
        <translation>Da dove vengono i candidati 2D di ogni vista: il rilevatore a parti, una simulazione dalle annotazioni, o rilevamenti di altri strumenti (vedi `mvreid import detections`)</translation>
    </message>
    <message>
        <source>Simulated (from the annotations)</source>
        <translation>Simulato (dalle annotazioni)</translation>
    </message>
    <message>
        <source>Parts-based detector (PBD)</source>
        <translation>Rilevatore basato su parti (PBD)</translation>
    </message>
    <message>
        <source>Imported detections</source>
        <translation>Rilevamenti importati</translation>
    </message>
    <message>
        <source>Detections</source>
        <translation>Rilevamenti</translation>
    </message>
    <message>
        <source>The dataset's source of imported detections (default: the only one)</source>
        <translation>La sorgente di rilevamenti importati del dataset (predefinita: l'unica)</translation>
    </message>
    <message>
        <source>the only one</source>
        <translation>l'unica</translation>
    </message>
    <message>
        <source>Minimum confidence</source>
        <translation>Confidenza minima</translation>
    </message>
    <message>
        <source>Imported joints below this confidence are left out</source>
        <translation>Le articolazioni importate sotto questa confidenza sono escluse</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modello</translation>
    </message>
    <message>
        <source>Parts model (.mat) of the original release, e.g. PARSE_model.mat</source>
        <translation>Modello a parti (.mat) della release originale, per esempio PARSE_model.mat</translation>
    </message>
    <message>
        <source>MATLAB models (*.mat)</source>
        <translation>Modelli MATLAB (*.mat)</translation>
    </message>
    <message>
        <source>Detection width</source>
        <translation>Larghezza di rilevamento</translation>
    </message>
    <message>
        <source>Images are downscaled to fit this size before detection</source>
        <translation>Le immagini sono ridotte a questa dimensione prima del rilevamento</translation>
    </message>
    <message>
        <source>Detection height</source>
        <translation>Altezza di rilevamento</translation>
    </message>
    <message>
        <source>Detection scales</source>
        <translation>Scale di rilevamento</translation>
    </message>
    <message>
        <source>Detection sizes relative to the target, separated by commas (e.g. 1,1.5,2): people too small for the model at the target size are found at a larger one</source>
        <translation>Dimensioni di rilevamento relative all'obiettivo, separate da virgole (per esempio 1,1.5,2): le persone troppo piccole per il modello alla dimensione obiettivo si trovano a una maggiore</translation>
    </message>
    <message>
        <source>NMS overlap</source>
        <translation>Sovrapposizione NMS</translation>
    </message>
    <message>
        <source>Non-maximum suppression with this overlap (the original uses 0.1); off keeps the candidates around each person for grouping</source>
        <translation>Soppressione dei non massimi con questa sovrapposizione (l'originale usa 0.1); disattivata tiene i candidati attorno a ogni persona per il raggruppamento</translation>
    </message>
    <message>
        <source>off</source>
        <translation>spenta</translation>
    </message>
    <message>
        <source>Detector candidates per view</source>
        <translation>Candidati del rilevatore per vista</translation>
    </message>
    <message>
        <source>Candidates the detector keeps per view before grouping</source>
        <translation>Candidati che il rilevatore tiene per vista prima del raggruppamento</translation>
    </message>
    <message>
        <source>Root threshold</source>
        <translation>Soglia della radice</translation>
    </message>
    <message>
        <source>Root score threshold of the detector</source>
        <translation>Soglia del punteggio della radice del rilevatore</translation>
    </message>
    <message>
        <source>Detection threads</source>
        <translation>Thread di rilevamento</translation>
    </message>
    <message>
        <source>Threads of the detector</source>
        <translation>Thread del rilevatore</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Tracciamento</translation>
    </message>
    <message>
        <source>Follow people over frame-sets</source>
        <translation>Segui le persone nei frame-set</translation>
    </message>
    <message>
        <source>Follow people over the frame-sets: a track id per person, gaps filled, filters and priors per track</source>
        <translation>Segue le persone attraverso i frame-set: un identificativo di traccia per persona, lacune colmate, filtri e vincoli per traccia</translation>
    </message>
    <message>
        <source>Gate</source>
        <translation>Soglia di associazione</translation>
    </message>
    <message>
        <source>Metres a person may be from where the track is expected (plus the fastest motion per second unseen)</source>
        <translation>Metri a cui una persona può trovarsi da dove la traccia è attesa (più il moto più veloce per ogni secondo non vista)</translation>
    </message>
    <message>
        <source>Fastest motion</source>
        <translation>Moto più veloce</translation>
    </message>
    <message>
        <source>Fastest motion of a person</source>
        <translation>Il moto più veloce di una persona</translation>
    </message>
    <message>
        <source>Longest gap</source>
        <translation>Lacuna più lunga</translation>
    </message>
    <message>
        <source>Frame-sets a track may miss; joints and people missing this long are filled in</source>
        <translation>Frame-set che una traccia può perdere; le articolazioni e le persone mancanti per questo tempo sono ricostruite</translation>
    </message>
    <message>
        <source>Smoothing</source>
        <translation>Levigatura</translation>
    </message>
    <message>
        <source>butterworth: zero-lag, forward-backward; one-euro: causal, for live use; none</source>
        <translation>butterworth: senza ritardo, avanti e indietro; one-euro: causale, per l'uso dal vivo; nessuno</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Nessuno</translation>
    </message>
    <message>
        <source>Butterworth (zero lag)</source>
        <translation>Butterworth (senza ritardo)</translation>
    </message>
    <message>
        <source>One-euro (causal)</source>
        <translation>One-euro (causale)</translation>
    </message>
    <message>
        <source>Cut-off</source>
        <translation>Frequenza di taglio</translation>
    </message>
    <message>
        <source>Butterworth cut-off, below half the frame-set rate</source>
        <translation>Frequenza di taglio di Butterworth, sotto la metà della frequenza dei frame-set</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>Ordine</translation>
    </message>
    <message>
        <source>Butterworth order of each pass</source>
        <translation>Ordine di Butterworth di ogni passata</translation>
    </message>
    <message>
        <source>Still cut-off</source>
        <translation>Taglio da fermo</translation>
    </message>
    <message>
        <source>One-euro cut-off of a still joint</source>
        <translation>Frequenza di taglio one-euro di un'articolazione ferma</translation>
    </message>
    <message>
        <source>Speed coefficient</source>
        <translation>Coefficiente di velocità</translation>
    </message>
    <message>
        <source>One-euro cut-off added per m/s of speed</source>
        <translation>Frequenza di taglio one-euro aggiunta per ogni m/s di velocità</translation>
    </message>
    <message>
        <source>Speed cut-off</source>
        <translation>Taglio della velocità</translation>
    </message>
    <message>
        <source>One-euro cut-off of its speed estimate</source>
        <translation>Frequenza di taglio one-euro della sua stima di velocità</translation>
    </message>
    <message>
        <source>Bone-length prior</source>
        <translation>Vincolo sulle lunghezze delle ossa</translation>
    </message>
    <message>
        <source>Fuse each frame-set again with the track's median bone lengths as a soft prior</source>
        <translation>Fonde di nuovo ogni frame-set con le lunghezze mediane delle ossa della traccia come vincolo morbido</translation>
    </message>
    <message>
        <source>Bone tolerance</source>
        <translation>Tolleranza delle ossa</translation>
    </message>
    <message>
        <source>Metres off its length at which a bone costs as much as a typical observation's error</source>
        <translation>Metri di scarto dalla sua lunghezza per cui un osso costa quanto l'errore di un'osservazione tipica</translation>
    </message>
    <message>
        <source>Consistent facing</source>
        <translation>Orientamento coerente</translation>
    </message>
    <message>
        <source>Exchange left and right where that keeps the person facing the way they face in the frame-sets around (flip-aware fusion cannot tell; wrong for people who turn quickly)</source>
        <translation>Scambia sinistra e destra dove questo mantiene la persona rivolta come nei frame-set vicini (la fusione con scambio non può distinguerlo; sbagliato per chi si gira in fretta)</translation>
    </message>
    <message>
        <source>Facing window</source>
        <translation>Finestra dell'orientamento</translation>
    </message>
    <message>
        <source>Seconds around a frame-set whose facings it must agree with</source>
        <translation>Secondi attorno a un frame-set con i cui orientamenti deve concordare</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>Confronto</translation>
    </message>
    <message>
        <source>Gallery</source>
        <translation>Galleria</translation>
    </message>
    <message>
        <source>Gallery models: frame-sets for everybody (0-2,7), per person (p1=0,4;p2=3), or leave-one-out (each frame-set in turn the queries, the others the gallery)</source>
        <translation>Modelli della galleria: frame-set per tutti (0-2,7), per persona (p1=0,4;p2=3), o leave-one-out (ogni frame-set a turno le interrogazioni, gli altri la galleria)</translation>
    </message>
    <message>
        <source>Descriptor</source>
        <translation>Descrittore</translation>
    </message>
    <message>
        <source>The descriptor taken at each joint</source>
        <translation>Il descrittore preso a ogni articolazione</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Distanza</translation>
    </message>
    <message>
        <source>Between two descriptors: correlation, chi-square, intersection or bhattacharyya for histograms, euclidean for SIFT and SURF</source>
        <translation>Tra due descrittori: correlazione, chi quadro, intersezione o Bhattacharyya per gli istogrammi, euclidea per SIFT e SURF</translation>
    </message>
    <message>
        <source>each descriptor's default (correlation, euclidean)</source>
        <translation>la predefinita di ogni descrittore (correlazione, euclidea)</translation>
    </message>
    <message>
        <source>Strategy</source>
        <translation>Strategia</translation>
    </message>
    <message>
        <source>Skeleton parts matching (spm), full skeleton matching (fsm), or fsm between views of the same camera (§3.3)</source>
        <translation>Corrispondenza per parti dello scheletro (spm), dello scheletro intero (fsm), o fsm tra viste della stessa telecamera (§3.3)</translation>
    </message>
    <message>
        <source>Skeleton parts matching (SPM)</source>
        <translation>Confronto per parti dello scheletro (SPM)</translation>
    </message>
    <message>
        <source>Full skeleton matching (FSM)</source>
        <translation>Confronto dello scheletro intero (FSM)</translation>
    </message>
    <message>
        <source>FSM, same camera</source>
        <translation>FSM, stessa telecamera</translation>
    </message>
    <message>
        <source>Every method</source>
        <translation>Ogni metodo</translation>
    </message>
    <message>
        <source>Evaluate every descriptor, distance and strategy (Table 4.2)</source>
        <translation>Valuta ogni descrittore, distanza e strategia (Tabella 4.2)</translation>
    </message>
    <message>
        <source>Joint weights</source>
        <translation>Pesi delle articolazioni</translation>
    </message>
    <message>
        <source>Joint weights: 14 values, 7 per joint group, or default (Table 4.1)</source>
        <translation>Pesi delle articolazioni: 14 valori, 7 per gruppo di articolazioni, o default (Tabella 4.1)</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Thread</translation>
    </message>
    <message>
        <source>Matching threads</source>
        <translation>Thread della corrispondenza</translation>
    </message>
    <message>
        <source>Sampling</source>
        <translation>Campionamento</translation>
    </message>
    <message>
        <source>Histogram bins</source>
        <translation>Intervalli dell'istogramma</translation>
    </message>
    <message>
        <source>Histogram bins per dimension (8 for RGB and HSV, 16 for rg by default)</source>
        <translation>Intervalli dell'istogramma per dimensione (8 per RGB e HSV, 16 per rg in modo predefinito)</translation>
    </message>
    <message>
        <source>the descriptor's default</source>
        <translation>il predefinito del descrittore</translation>
    </message>
    <message>
        <source>Square side</source>
        <translation>Lato del quadrato</translation>
    </message>
    <message>
        <source>Square patches: side as a fraction of the skeleton height</source>
        <translation>Riquadri quadrati: lato come frazione dell'altezza dello scheletro</translation>
    </message>
    <message>
        <source>Patches</source>
        <translation>Riquadri</translation>
    </message>
    <message>
        <source>With fused results: body (each joint's part of the projected 3D body, on the person's pixels) or squares (a square at each reprojected joint, the method's §3.1)</source>
        <translation>Con risultati fusi: body (la parte del corpo 3D proiettato di ogni articolazione, sui pixel della persona) o squares (un quadrato a ogni articolazione riproiettata, §3.1 del metodo)</translation>
    </message>
    <message>
        <source>Parts of the body</source>
        <translation>Parti del corpo</translation>
    </message>
    <message>
        <source>Squares at the joints</source>
        <translation>Quadrati alle articolazioni</translation>
    </message>
    <message>
        <source>Mask the squares</source>
        <translation>Maschera i quadrati</translation>
    </message>
    <message>
        <source>With square patches: keep only the person's pixels of each square</source>
        <translation>Con riquadri quadrati: tiene solo i pixel della persona in ogni quadrato</translation>
    </message>
    <message>
        <source>Background</source>
        <translation>Sfondo</translation>
    </message>
    <message>
        <source>Empty scene per camera for the person masks: median (of the recording's frame-sets), none, or a folder of &lt;camera&gt;.png|jpg</source>
        <translation>Scena vuota per telecamera per le maschere delle persone: median (dei frame-set della registrazione), none, o una cartella di &lt;camera&gt;.png|jpg</translation>
    </message>
    <message>
        <source>Background frame-sets</source>
        <translation>Frame-set dello sfondo</translation>
    </message>
    <message>
        <source>Frame-sets the median background uses at most</source>
        <translation>Frame-set usati al massimo dallo sfondo mediano</translation>
    </message>
    <message>
        <source>Foreground threshold</source>
        <translation>Soglia del primo piano</translation>
    </message>
    <message>
        <source>Summed BGR difference from the background above which a pixel is a person's</source>
        <translation>Differenza BGR sommata dallo sfondo oltre la quale un pixel è di una persona</translation>
    </message>
    <message>
        <source>Body scale</source>
        <translation>Scala del corpo</translation>
    </message>
    <message>
        <source>Scale of the body shape around the 3D skeleton</source>
        <translation>Scala della forma del corpo attorno allo scheletro 3D</translation>
    </message>
    <message>
        <source>Minimum joint pixels</source>
        <translation>Pixel minimi per articolazione</translation>
    </message>
    <message>
        <source>A joint with fewer visible pixels of its part of the body is not described</source>
        <translation>Un'articolazione con meno pixel visibili della sua parte del corpo non è descritta</translation>
    </message>
    <message>
        <source>Keep occluded joints</source>
        <translation>Tieni le articolazioni occluse</translation>
    </message>
    <message>
        <source>Describe joints hidden by another person too</source>
        <translation>Descrive anche le articolazioni nascoste da un'altra persona</translation>
    </message>
    <message>
        <source>Facing</source>
        <translation>Orientamento</translation>
    </message>
    <message>
        <source>Which evidence decides the way each person faces (faces in the head region, face keypoints of imported detections, the direction of travel of a track): a person it says is mirrored has left and right exchanged as a whole</source>
        <translation>Quali indizi decidono verso dove guarda ogni persona (volti nella regione della testa, punti del volto dei rilevamenti importati, la direzione di marcia di una traccia): una persona che dicono specchiata ha sinistra e destra scambiate per intero</translation>
    </message>
    <message>
        <source>All that apply</source>
        <translation>Tutti quelli applicabili</translation>
    </message>
    <message>
        <source>None (as fused)</source>
        <translation>Nessuno (come fusa)</translation>
    </message>
    <message>
        <source>Faces</source>
        <translation>Volti</translation>
    </message>
    <message>
        <source>Face keypoints</source>
        <translation>Punti del volto</translation>
    </message>
    <message>
        <source>Direction of travel</source>
        <translation>Direzione di marcia</translation>
    </message>
</context>
</TS>